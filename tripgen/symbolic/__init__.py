"""Pure functions from a model to casadi expressions and Functions."""
