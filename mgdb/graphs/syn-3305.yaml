id: syn-3305
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.19032268088373688, volume: 0.11476798354407405,
  height: 0.8041897319005753}
- {id: 1, label: LEG_B, length: 0.2248903891921924, volume: 0.24260390828241274, height: 0.3978705519753432}
- {id: 2, label: LOWBODY, length: 0.07221960200000764, volume: 0.17230322463548914,
  height: 0.6631230805575242}
- {id: 3, label: BODY, length: 0.015815751830285534, volume: 0.015003932482303832,
  height: 0.783132530120482}
- {id: 4, label: LEG_A, length: 0.23756736593149846, volume: 0.24357190392643235,
  height: 0.2664776754075124}
- {id: 5, label: HEAD, length: 0.07969468304974878, volume: 0.11730897210962551, height: 0.9031419796834397}
- {id: 6, label: ARM_A, length: 0.17948952711253027, volume: 0.09444007501966242,
  height: 0.8059667240390129}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
