"""Ensembles: sampling plans, the samples solved by a base study, and their run on a Dask cluster."""
