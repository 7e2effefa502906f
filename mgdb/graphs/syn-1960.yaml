id: syn-1960
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.19381954376648333, volume: 0.10779816513761467,
  height: 0.7811885084612358}
- {id: 1, label: BODY, length: 0.07715094510583516, volume: 0.15099388379204895, height: 0.6891774891774891}
- {id: 2, label: LEG_B, length: 0.2748866233079989, volume: 0.2780007645259939, height: 0.2707292707292707}
- {id: 3, label: HEAD, length: 0.08070886345575194, volume: 0.13226299694189603, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.2175309200731037, volume: 0.2294533639143731, height: 0.4480519480519481}
- {id: 5, label: ARM_A, length: 0.15590310429082704, volume: 0.10149082568807341,
  height: 0.683673469387755}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
