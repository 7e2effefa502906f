id: syn-2295
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c4
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.08842511742979209, volume: 0.09236056418701225,
  height: 0.8004032258064516}
- {id: 1, label: LOWARM_B, length: 0.08660670386535563, volume: 0.03758860170401661,
  height: 0.9731182795698926}
- {id: 2, label: HEAD, length: 0.0736096926880119, volume: 0.021837187656619173, height: 0.9222222222222219}
- {id: 3, label: LEG_B, length: 0.18344083711078266, volume: 0.2588959690699506, height: 0.27122241086587434}
- {id: 4, label: BODY, length: 0.05569424525220988, volume: 0.1287320111691845, height: 0.5737327188940092}
- {id: 5, label: HEAD, length: 0.07749397900562313, volume: 0.06071454141905921, height: 0.8303091397849462}
- {id: 6, label: LEG_A, length: 0.1860879106650651, volume: 0.2549581155581013, height: 0.26809067131647774}
- {id: 7, label: HEAD, length: 0.07360969268801193, volume: 0.022338369012672728,
  height: 0.9222222222222219}
- {id: 8, label: ARM_A, length: 0.08842511742979206, volume: 0.09085702011885158,
  height: 0.8004032258064516}
- {id: 9, label: LOWARM_A, length: 0.08660670386535563, volume: 0.031717620104532114,
  height: 0.9731182795698924}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 8]
- [1, 2]
- [1, 5]
- [1, 7]
- [1, 9]
- [2, 5]
- [2, 7]
- [2, 9]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 7]
- [5, 8]
- [5, 9]
- [7, 8]
- [7, 9]
- [8, 9]
