"""Firmware for the user's own robot: a CMake project that runs its generated C (``kit``)."""
