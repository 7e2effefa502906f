id: syn-4564
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_A, length: 0.20251921567711506, volume: 0.13252173913043477,
  height: 0.6896551724137933}
- {id: 1, label: BODY, length: 0.04050024656006658, volume: 0.05286956521739131, height: 0.7205882352941178}
- {id: 2, label: HEAD_UPARM, length: 0.12319989427280172, volume: 0.2232173913043478,
  height: 0.8823529411764707}
- {id: 3, label: LEG_B, length: 0.23633459688494374, volume: 0.14808695652173914,
  height: 0.2026143790849673}
- {id: 4, label: BODY_LEGS, length: 0.11184742061542499, volume: 0.2167826086956522,
  height: 0.5661764705882354}
- {id: 5, label: LEG_A, length: 0.21451533033285033, volume: 0.14408695652173914,
  height: 0.22794117647058829}
- {id: 6, label: LOWARM_A, length: 0.0710832956567975, volume: 0.08243478260869566,
  height: 0.6644385026737967}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
