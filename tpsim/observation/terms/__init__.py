"""The terms of the observation model: each one module-level class with the ``Term`` protocol
(``tpsim.observation.terms.base``), registered by one line of ``tpsim.observation.registry``."""
