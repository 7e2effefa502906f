id: syn-4199
topology: ARM+BODY+BODY_UPARM+HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 840
nodes:
- {id: 0, label: LOWARM_A, length: 0.11384102904118065, volume: 0.10066950699939135,
  height: 0.48490338164251207}
- {id: 1, label: LEG_A, length: 0.1612906093329503, volume: 0.09470480827754107, height: 0.18840579710144928}
- {id: 2, label: LEG_B, length: 0.07989233751344679, volume: 0.11284236153377968,
  height: 0.4615384615384615}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.10313831803753401, volume: 0.19160073037127207,
  height: 0.8695652173913042}
- {id: 4, label: BODY_UPARM, length: 0.0632888661932911, volume: 0.11004260499087036,
  height: 0.6657883179622309}
- {id: 5, label: ARM_A, length: 0.0515166953447463, volume: 0.07802799756542908, height: 0.6884057971014492}
- {id: 6, label: BODY, length: 0.022663195793056028, volume: 0.01862446743761412,
  height: 0.5591787439613527}
- {id: 7, label: LEG_A, length: 0.21044817236197536, volume: 0.11442483262325015,
  height: 0.18570616652458083}
- {id: 8, label: LOWARM_B, length: 0.13448167727947163, volume: 0.08070602556299451,
  height: 0.54221302047389}
- {id: 9, label: LEG_B, length: 0.059439099102347806, volume: 0.09835666463785757,
  height: 0.4793344068706388}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 6]
- [2, 8]
- [2, 9]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [6, 8]
- [6, 9]
- [7, 8]
- [7, 9]
- [8, 9]
