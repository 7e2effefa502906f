id: syn-1150
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16567785398249898, volume: 0.1137647663071392, height: 0.6797884841363101}
- {id: 1, label: LEG_B, length: 0.2318046425814873, volume: 0.22598870056497175, height: 0.40712771595124536}
- {id: 2, label: BODY, length: 0.07086433429571916, volume: 0.1272898476288307, height: 0.6625086625086626}
- {id: 3, label: HEAD, length: 0.10363463908692992, volume: 0.16033213490840612, height: 0.8843843843843843}
- {id: 4, label: LEG_A, length: 0.2618662705812732, volume: 0.2549221023797295, height: 0.27187187187187173}
- {id: 5, label: ARM_A, length: 0.16615225947209136, volume: 0.11770244821092278,
  height: 0.6709753231492362}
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
