id: syn-4100
topology: ARM+BODY_LEGS+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_A, length: 0.24768048767781053, volume: 0.10980243161094226,
  height: 0.6852130325814536}
- {id: 1, label: BODY_LEGS, length: 0.23924468590231981, volume: 0.4987335359675786,
  height: 0.5696594427244583}
- {id: 2, label: LEG_B, length: 0.1916904885512576, volume: 0.1019503546099291, height: 0.15453216374269002}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.11228386417652905, volume: 0.19592198581560286,
  height: 0.8944788441692466}
- {id: 4, label: LEG_A, length: 0.20910047369208304, volume: 0.09359169199594732,
  height: 0.17392619479733815}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
