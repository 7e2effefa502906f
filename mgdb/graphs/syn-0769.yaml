id: syn-0769
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.22006962769608543, volume: 0.12887081639036596,
  height: 0.5865280485163525}
- {id: 1, label: LEG_B, length: 0.16043309083486174, volume: 0.0799708059639245, height: 0.17032163742690062}
- {id: 2, label: LEG_A, length: 0.1007446772015563, volume: 0.16432071733917214, height: 0.41729323308270677}
- {id: 3, label: BODY, length: 0.05613042417192158, volume: 0.061933062245855486,
  height: 0.5224171539961014}
- {id: 4, label: LOWBODY, length: 0.021543647594287032, volume: 0.013971431550411844,
  height: 0.5}
- {id: 5, label: BODY_ARM, length: 0.06677574941244455, volume: 0.12417891773537691,
  height: 0.6150983519404574}
- {id: 6, label: HEAD_UPARM, length: 0.11312501505242538, volume: 0.18319257637368366,
  height: 0.8593051255589955}
- {id: 7, label: LEG_A, length: 0.261177768036418, volume: 0.24356167240120946, height: 0.2579421526789948}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 7]
- [5, 6]
