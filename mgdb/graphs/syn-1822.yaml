id: syn-1822
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1541757345418858, volume: 0.09722888100489022, height: 0.8426666666666663}
- {id: 1, label: LEG_B, length: 0.24320103071221663, volume: 0.252948508965385, height: 0.27499999999999997}
- {id: 2, label: BODY, length: 0.07052223171365014, volume: 0.18726627672835364, height: 0.6875}
- {id: 3, label: HEAD, length: 0.13209719353000005, volume: 0.12388531978137886, height: 0.9300000000000002}
- {id: 4, label: LEG_A, length: 0.24280273747640968, volume: 0.2433598619234826, height: 0.27499999999999997}
- {id: 5, label: ARM_A, length: 0.1572010720258376, volume: 0.09531115159650974, height: 0.8426666666666663}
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
