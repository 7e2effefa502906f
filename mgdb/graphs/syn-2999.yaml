id: syn-2999
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1282895595875386, volume: 0.062286105407255314,
  height: 0.8271604938271606}
- {id: 1, label: HEAD_UPARM, length: 0.09460124067392053, volume: 0.21773518898775573,
  height: 0.9012345679012346}
- {id: 2, label: ARM_A, length: 0.04879038824881184, volume: 0.0638071336223287, height: 0.7582304526748972}
- {id: 3, label: LEG_B, length: 0.2934021033840598, volume: 0.22815423226100845, height: 0.27244478038128833}
- {id: 4, label: BODY, length: 0.0628593883587345, volume: 0.11407711613050422, height: 0.6416011971567529}
- {id: 5, label: LOWARM_A, length: 0.08013576058648442, volume: 0.060004563084645225,
  height: 0.7251616696061142}
- {id: 6, label: LEG_A, length: 0.2919215591604504, volume: 0.2539356605065024, height: 0.3039005188763644}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
