id: syn-4560
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_A, length: 0.18019904070401516, volume: 0.08869626127309342,
  height: 0.7795468462951625}
- {id: 1, label: BODY_LEGS, length: 0.18623086187194984, volume: 0.42509412485771825,
  height: 0.6549295774647887}
- {id: 2, label: HEAD_UPARM, length: 0.0968329163954662, volume: 0.176604500481569,
  height: 0.915492957746479}
- {id: 3, label: LEG_B, length: 0.26069028650954407, volume: 0.1562910428158655, height: 0.22649409973353632}
- {id: 4, label: LEG_A, length: 0.2760468945190248, volume: 0.15331407057175378, height: 0.22839741149600307}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
