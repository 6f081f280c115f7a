"""Gramian-based optimal sensor placement (paper Sec. 5)."""
