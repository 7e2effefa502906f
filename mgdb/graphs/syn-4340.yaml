id: syn-4340
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 90
nodes:
- {id: 0, label: LEG_B, length: 0.22535769955354543, volume: 0.2567695002020747, height: 0.2766081871345028}
- {id: 1, label: ARM_B, length: 0.17185568451140115, volume: 0.10157618213660245,
  height: 0.8601443123938878}
- {id: 2, label: HEAD, length: 0.078630088717061, volume: 0.11383537653239931, height: 0.9009046052631577}
- {id: 3, label: BODY, length: 0.09145974626336817, volume: 0.21716287215411562, height: 0.6779970760233918}
- {id: 4, label: LEG_A, length: 0.2590632674010853, volume: 0.23777448470968612, height: 0.2666487647690655}
- {id: 5, label: ARM_A, length: 0.17363351355353887, volume: 0.07288158426512192,
  height: 0.8851867572156196}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
