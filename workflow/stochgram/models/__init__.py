"""Example systems of the paper."""
