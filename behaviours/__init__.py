"""py_trees leaves and decorators, one concept per file.

They reach the world only through the protocols in ``executive.protocols``, handed to them in
``setup(services=...)``.
"""
