"""TriP's example robots (``trip_robots``), as tripgen models: ``triped``, ``triped_leg`` and
``excavator_rr`` hold module-level Robots as TriP's modules do."""
