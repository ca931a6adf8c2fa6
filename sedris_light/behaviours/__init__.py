"""Directional light behaviours beyond the pyramid: one module per DRM class (cone, blend)."""
