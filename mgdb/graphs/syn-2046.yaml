id: syn-2046
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat+hand_on_belly_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
  left_arm_pose: hand_on_belly_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.21047548786403183, volume: 0.12344796784278696,
  height: 0.5884074941451992}
- {id: 1, label: LEG_B, length: 0.18584007839910133, volume: 0.08083966056275123,
  height: 0.1693989071038251}
- {id: 2, label: LEG_A, length: 0.11234310125863556, volume: 0.18150960250111658,
  height: 0.4120218579234972}
- {id: 3, label: LOWARM_A, length: 0.08459702566960156, volume: 0.1821348816435909,
  height: 0.6065573770491803}
- {id: 4, label: HEAD_UPARM, length: 0.11397068859688024, volume: 0.1780259044216168,
  height: 0.8606557377049181}
- {id: 5, label: LEG_A, length: 0.29277361821174963, volume: 0.2540419830281376, height: 0.2474629195940672}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
