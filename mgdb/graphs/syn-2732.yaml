id: syn-2732
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1965312215400801, volume: 0.12521882401400472, height: 0.8760364842454395}
- {id: 1, label: LEG_B, length: 0.2316239199482097, volume: 0.26320667284522703, height: 0.23458792991563915}
- {id: 2, label: BODY, length: 0.06732294319045513, volume: 0.1733086190917516, height: 0.5755597014925373}
- {id: 3, label: HEAD, length: 0.07323858929840271, volume: 0.07053856451446812, height: 0.8274253731343283}
- {id: 4, label: LEG_A, length: 0.2404097347896956, volume: 0.25012872000823805, height: 0.23426346528228417}
- {id: 5, label: ARM_A, length: 0.19087359123315678, volume: 0.11759859952631035,
  height: 0.877185501066098}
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
