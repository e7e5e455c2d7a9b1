"""Generated kernels (see natmetric.codegen); do not edit."""
