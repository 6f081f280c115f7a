"""The UAV wind-estimation experiment (paper Sec. 3 and 6.1): the planar aircraft model
(:mod:`.model`) and the noise study (:mod:`.noise_study`)."""
