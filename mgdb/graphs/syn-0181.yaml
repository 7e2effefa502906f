id: syn-0181
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: LEG_B, length: 0.3135778399304939, volume: 0.2596273291925466, height: 0.26900933095096274}
- {id: 1, label: BODY_ARM, length: 0.10712333259947004, volume: 0.24099378881987576,
  height: 0.6912100456621005}
- {id: 2, label: HEAD_UPARM, length: 0.1009507648187851, volume: 0.1638198757763975,
  height: 0.8972602739726028}
- {id: 3, label: LEG_A, length: 0.2841431060558649, volume: 0.2340062111801242, height: 0.44661883018047405}
- {id: 4, label: ARM_A, length: 0.19420495659538609, volume: 0.1015527950310559, height: 0.8390410958904111}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
