"""Drawing: road maps, agents' boxes, predictions, case figures, clips and the inspect page.

Modules import downward only: ``style`` -> ``maps`` / ``axes`` / ``agents`` / ``predictions``
-> ``case`` / ``animation``; ``page`` stands alone. Plain geometry and ``RoadMap`` live in
``tpsim.format`` because the simulators build maps too. matplotlib and sumolib are imported
inside the functions that draw or read, so importing tpsim.viz is cheap.
"""
