"""Flapping-wing model: FE plate (:mod:`.plate`), frame kinematics (:mod:`.kinematics`),
reduced-model simulation and Gramian ensembles (:mod:`.simulate`)."""
