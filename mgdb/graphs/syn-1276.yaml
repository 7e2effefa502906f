id: syn-1276
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM*2/c3
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.237764395035446, volume: 0.2784138743896279, height: 0.24593014066698282}
- {id: 1, label: HEAD_UPARM, length: 0.10119557496972816, volume: 0.18243812089577371,
  height: 0.8508771929824562}
- {id: 2, label: BODY_ARM, length: 0.06494177449650765, volume: 0.118875231520458,
  height: 0.6033138401559454}
- {id: 3, label: BODY, length: 0.017972425700365717, volume: 0.010018521636639166,
  height: 0.7105263157894737}
- {id: 4, label: LOWBODY, length: 0.07126264193831329, volume: 0.03712746253578044,
  height: 0.5592769803296119}
- {id: 5, label: LEG_A, length: 0.21846070956199715, volume: 0.18639501599595892,
  height: 0.2263501891984864}
- {id: 6, label: LOWBODY, length: 0.07636593240277892, volume: 0.03788516585283718,
  height: 0.669365721997301}
- {id: 7, label: LOWARM_A, length: 0.07888799327240728, volume: 0.07181343660548914,
  height: 0.5064327485380117}
- {id: 8, label: ARM_A, length: 0.0903305241601151, volume: 0.06583599932648594, height: 0.7418546365914787}
- {id: 9, label: LOWARM_B, length: 0.04281802846234085, volume: 0.011197171240949657,
  height: 0.6315789473684211}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [4, 9]
- [5, 7]
- [6, 8]
- [6, 9]
- [7, 9]
- [8, 9]
