"""The stiffness profiles of ``wing.stiffness`` (a module of its own, without imports, so that
the workflow reads them when it parses the config)."""

__all__ = ["STIFFNESS"]

#: ``uniform``, or ``graded`` (``wing.stiffness_gradient``, :func:`.fe.youngs_modulus_field`).
STIFFNESS = ("uniform", "graded")
