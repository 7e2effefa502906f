id: syn-1587
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l+knee_raised_r+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17650378300905342, volume: 0.08616749563113321,
  height: 0.6424352567014994}
- {id: 1, label: BODY, length: 0.01578612312326637, volume: 0.01465250705740019, height: 0.758998435054773}
- {id: 2, label: HEAD, length: 0.08217623732628768, volume: 0.11009544293587849, height: 0.8873239436619719}
- {id: 3, label: LOWBODY, length: 0.07264901126341083, volume: 0.2107810189541605,
  height: 0.6273474178403755}
- {id: 4, label: LEG_B, length: 0.24745268011676164, volume: 0.24989917999731148,
  height: 0.25960307298335467}
- {id: 5, label: ARM_A, length: 0.17482608532442087, volume: 0.0954429358784783, height: 0.7894437331057049}
- {id: 6, label: LEG_A, length: 0.2306060798367993, volume: 0.23296141954563787, height: 0.2813625941696692}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
