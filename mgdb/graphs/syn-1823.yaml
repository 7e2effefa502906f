id: syn-1823
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17667879519971424, volume: 0.09997130010523296,
  height: 0.8230303030303029}
- {id: 1, label: LEG_B, length: 0.21833106195722254, volume: 0.23782646130297525,
  height: 0.2934472934472933}
- {id: 2, label: BODY, length: 0.08219373591438336, volume: 0.20137759494881857, height: 0.6669281045751635}
- {id: 3, label: HEAD, length: 0.07710437594009083, volume: 0.12111355591696166, height: 0.8991666666666666}
- {id: 4, label: LEG_A, length: 0.26901323578887476, volume: 0.24136611499091173,
  height: 0.25711583924349873}
- {id: 5, label: ARM_A, length: 0.17667879519971424, volume: 0.0983449727351, height: 0.8230303030303029}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
