id: syn-3650
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r+lunge_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
  left_arm_pose: lunge_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.024587875013024733, volume: 0.0025146689019279124,
  height: 0.5662650602409639}
- {id: 1, label: ARM_B, length: 0.11881537379607196, volume: 0.10507723625913062,
  height: 0.6939185312679288}
- {id: 2, label: UNLABELED, length: 0.014959468844868403, volume: 0.0005388576218416955,
  height: 0.5903614457831325}
- {id: 3, label: LEG_B, length: 0.2123298450969225, volume: 0.21739911387857738, height: 0.38895582329317274}
- {id: 4, label: HEAD_UPARM, length: 0.08855806821703778, volume: 0.14207879295892706,
  height: 0.8965863453815262}
- {id: 5, label: BODY, length: 0.0772491374973129, volume: 0.15555023350496944, height: 0.6693022088353414}
- {id: 6, label: LEG_A, length: 0.24395880635362782, volume: 0.26990779547359595,
  height: 0.2723200494284831}
- {id: 7, label: ARM_A, length: 0.19161760275590556, volume: 0.10621482457190755,
  height: 0.871318607764391}
- {id: 8, label: UNLABELED, length: 0.013340941266952674, volume: 0.0002394922763740869,
  height: 0.9036144578313253}
- {id: 9, label: UNLABELED, length: 0.014582881158275635, volume: 0.0004789845527481738,
  height: 0.8945783132530122}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
