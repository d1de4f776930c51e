"""thorax_ocp."""
