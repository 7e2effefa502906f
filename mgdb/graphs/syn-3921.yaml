id: syn-3921
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2520
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2520
nodes:
- {id: 0, label: LEG_A, length: 0.2820289235896443, volume: 0.25811666442139297, height: 0.3436619718309859}
- {id: 1, label: LEG_B, length: 0.2160137481138868, volume: 0.2341371413175266, height: 0.41705790297339596}
- {id: 2, label: LOWBODY, length: 0.06901867123157593, volume: 0.16017782567695002,
  height: 0.7208706786171576}
- {id: 3, label: ARM_B, length: 0.16812771615093192, volume: 0.11006331671830795,
  height: 0.7198748043818466}
- {id: 4, label: BODY, length: 0.01924122656863842, volume: 0.024922538057389195,
  height: 0.8059467918622848}
- {id: 5, label: ARM_A, length: 0.15897347556527439, volume: 0.08648794288023709,
  height: 0.7995131281516257}
- {id: 6, label: HEAD, length: 0.08659623878004823, volume: 0.12609457092819615, height: 0.9151318165402672}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
