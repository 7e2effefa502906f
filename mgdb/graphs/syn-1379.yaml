id: syn-1379
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17632406431389655, volume: 0.09523185747969609,
  height: 0.8400974025974027}
- {id: 1, label: BODY_LEGS, length: 0.18087638690105703, volume: 0.49882106366256224,
  height: 0.5844155844155844}
- {id: 2, label: BODY, length: 0.02008247822787173, volume: 0.013361278490961487,
  height: 0.7997835497835498}
- {id: 3, label: LEG_B, length: 0.16778434672702858, volume: 0.1091171076761855, height: 0.1948051948051948}
- {id: 4, label: HEAD, length: 0.07946145224744507, volume: 0.10099554624050301, height: 0.9149659863945575}
- {id: 5, label: LEG_A, length: 0.1844136537443738, volume: 0.09143306261461882, height: 0.1889020070838253}
- {id: 6, label: ARM_A, length: 0.19105761783832717, volume: 0.09104008383547288,
  height: 0.9218073593073592}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
