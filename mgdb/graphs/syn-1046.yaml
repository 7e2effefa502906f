id: syn-1046
topology: ARM_C+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_C, length: 0.3798872569776253, volume: 0.20623828191580024, height: 0.793724279835391}
- {id: 1, label: LOWBODY, length: 0.0715606039538276, volume: 0.052497017214930976,
  height: 0.6982323232323232}
- {id: 2, label: BODY, length: 0.07397728985971783, volume: 0.03187318902335094, height: 0.8546296296296296}
- {id: 3, label: BODY_LEGS, length: 0.33180886201132587, volume: 0.557951252769729,
  height: 0.3405448717948718}
- {id: 4, label: LOWBODY, length: 0.060276948236956784, volume: 0.03817964888358616,
  height: 0.7520576131687242}
- {id: 5, label: HEAD, length: 0.08248903896054649, volume: 0.11326061019260271, height: 0.9216820987654322}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
