id: syn-2025
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.2095121946556887, volume: 0.12220032252284536, height: 0.5884074941451992}
- {id: 1, label: LEG_B, length: 0.18498953524475806, volume: 0.08107865973839813,
  height: 0.1693989071038251}
- {id: 2, label: LEG_A, length: 0.11182893522654844, volume: 0.18204622827450279,
  height: 0.4120218579234972}
- {id: 3, label: BODY_ARM, length: 0.08825415130336906, volume: 0.18482350833184016,
  height: 0.6065573770491803}
- {id: 4, label: HEAD_UPARM, length: 0.11398151634632443, volume: 0.1757749507256764,
  height: 0.8606557377049181}
- {id: 5, label: LEG_A, length: 0.29143366722331143, volume: 0.25407633040673716,
  height: 0.2474629195940672}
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
