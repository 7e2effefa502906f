id: syn-3392
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 2
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24245543288399354, volume: 0.2307512286449801, height: 0.26839506172839495}
- {id: 1, label: LOWBODY, length: 0.07305618284909146, volume: 0.17499414930961854,
  height: 0.7138888888888889}
- {id: 2, label: LEG_A, length: 0.23618664495290492, volume: 0.2432131991575006, height: 0.29516339869281044}
- {id: 3, label: ARM_B, length: 0.19023037608145488, volume: 0.13251813714018254,
  height: 0.8692063492063493}
- {id: 4, label: BODY, length: 0.029139122296823812, volume: 0.03709337701848818,
  height: 0.8592592592592593}
- {id: 5, label: HEAD, length: 0.046770334948793235, volume: 0.10174350573367658,
  height: 0.9466666666666667}
- {id: 6, label: ARM_A, length: 0.15841300047577253, volume: 0.07828223730400187,
  height: 0.8993548387096775}
- {id: 7, label: UNLABELED, length: 0.023748905511165697, volume: 0.001404165691551603,
  height: 0.8346666666666667}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
