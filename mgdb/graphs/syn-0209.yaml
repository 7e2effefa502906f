id: syn-0209
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1883659458649538, volume: 0.13116801998750782, height: 0.9108952702702703}
- {id: 1, label: LEG_B, length: 0.25321722600937024, volume: 0.25968144909431606,
  height: 0.26537406972189564}
- {id: 2, label: BODY, length: 0.07316262392120905, volume: 0.17863835103060588, height: 0.6759759759759758}
- {id: 3, label: HEAD, length: 0.06743987282508866, volume: 0.07526545908806996, height: 0.8773388773388774}
- {id: 4, label: LEG_A, length: 0.22944838551442437, volume: 0.23485321673953782,
  height: 0.4405834405834406}
- {id: 5, label: ARM_A, length: 0.18836594586495378, volume: 0.12039350405996252,
  height: 0.9108952702702703}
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
