"""Problem files: the schema of every section, the catalog of scalar parameters, reading and
validation, measured data, and the model values a problem gives."""
