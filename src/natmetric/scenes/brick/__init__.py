"""Duran's brick on a slowly tilted slope (section V B, Fig. H)."""
