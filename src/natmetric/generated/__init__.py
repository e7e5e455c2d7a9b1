"""Generated kernels (see natmetric.codegen.render); do not edit."""
