"""Simple shear at an imposed rate or stress: Bingham's law from the natural metric."""
