id: syn-1014
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.2907403430204241, volume: 0.268806161745828, height: 0.23992852501624437}
- {id: 1, label: ARM_A, length: 0.21195802499326769, volume: 0.10577663671373555,
  height: 0.6747638326585697}
- {id: 2, label: BODY_ARM, length: 0.07457923012047268, volume: 0.1602053915275995,
  height: 0.6042884990253411}
- {id: 3, label: HEAD_UPARM, length: 0.12528447963429254, volume: 0.1815147625160462,
  height: 0.8508771929824562}
- {id: 4, label: LEG_A, length: 0.29743792223154303, volume: 0.28369704749679076,
  height: 0.24624624624624628}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
