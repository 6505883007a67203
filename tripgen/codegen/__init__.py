"""Model → IR → C text → disk.  ``api.generate`` is the entry point."""
