id: syn-2551
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arm_on_body_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.19480231595435224, volume: 0.09991559400717452,
  height: 0.7406994047619047}
- {id: 1, label: LEG_B, length: 0.2646108057838664, volume: 0.25691074066258707, height: 0.27050264550264547}
- {id: 2, label: BODY, length: 0.07978086442011906, volume: 0.15161426461278754, height: 0.6733630952380953}
- {id: 3, label: HEAD_UPARM, length: 0.09440416269061805, volume: 0.15520151930787088,
  height: 0.8922305764411027}
- {id: 4, label: LEG_A, length: 0.26148874180909065, volume: 0.24583245410424145,
  height: 0.27050264550264547}
- {id: 5, label: ARM_A, length: 0.10491310934195366, volume: 0.09052542730533869,
  height: 0.7166666666666666}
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
