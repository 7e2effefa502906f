id: syn-2010
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_r+lunge_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_r
  left_arm_pose: lunge_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09749214301687882, volume: 0.18855285193576987,
  height: 0.8958492487904253}
- {id: 1, label: LEG_B, length: 0.2677882956861629, volume: 0.25268446458476995, height: 0.4536599763872491}
- {id: 2, label: BODY_ARM, length: 0.09569778980229798, volume: 0.20135947197320458,
  height: 0.6823593073593073}
- {id: 3, label: LEG_A, length: 0.30664442633833766, volume: 0.2585952122943552, height: 0.2638146167557932}
- {id: 4, label: ARM_A, length: 0.23237734515632258, volume: 0.09880799921190031,
  height: 0.8790283790283789}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
