"""Code generation: SymPy expressions -> NumPy/mpmath modules through Jinja2 templates."""
