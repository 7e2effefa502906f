id: syn-0631
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+t_pose+t_pose+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: t_pose
  left_arm_pose: t_pose
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.15410723078720276, volume: 0.10610610610610612,
  height: 0.7562162162162162}
- {id: 1, label: HEAD, length: 0.08390540682015199, volume: 0.11989767545323102, height: 0.897804054054054}
- {id: 2, label: LEG_B, length: 0.25732311270684893, volume: 0.2451340229118007, height: 0.2722829212190913}
- {id: 3, label: BODY, length: 0.07561767685944167, volume: 0.18651985318651987, height: 0.6697635135135135}
- {id: 4, label: LEG_A, length: 0.2609941111304946, volume: 0.233789344900456, height: 0.271995399654974}
- {id: 5, label: ARM_A, length: 0.16805246169586016, volume: 0.10855299744188635,
  height: 0.8441722972972974}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
