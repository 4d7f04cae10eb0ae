"""Drawing: road maps, agents' boxes, predictions, case figures, clips and the inspect page.

Modules import downward only: ``style`` -> ``maps`` / ``agents`` /
``predictions`` -> ``case`` / ``animation`` -> ``page``. matplotlib and sumolib are imported
inside the functions that draw or read, so importing tpsim.viz is cheap.
"""
