"""Validation cases, one module each, owning its constants (sph3d.validate
registers them for ``python3 -m sph3d validate CASE``)."""
