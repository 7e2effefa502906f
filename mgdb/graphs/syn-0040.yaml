id: syn-0040
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23956024386323865, volume: 0.23982628277304166,
  height: 0.27009222661396576}
- {id: 1, label: ARM_B, length: 0.1720152787355059, volume: 0.0990831590799421, height: 0.7981366459627328}
- {id: 2, label: LOWBODY, length: 0.08601710649473153, volume: 0.21296445230818722,
  height: 0.6884057971014493}
- {id: 3, label: LEG_A, length: 0.2561172282226609, volume: 0.24513430915232426, height: 0.289855072463768}
- {id: 4, label: BODY, length: 0.03300124796299324, volume: 0.03876467749718514, height: 0.8333333333333334}
- {id: 5, label: HEAD, length: 0.057043774459593785, volume: 0.1010133504905903, height: 0.9347826086956522}
- {id: 6, label: ARM_A, length: 0.1562451202612759, volume: 0.06321376869872929, height: 0.8426501035196687}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
