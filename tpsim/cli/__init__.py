"""The ``tpsim`` command line: one module per command, assembled in ``main``."""
