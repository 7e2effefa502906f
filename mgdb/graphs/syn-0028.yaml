id: syn-0028
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2408629183263882, volume: 0.24690971678923485, height: 0.27147147147147144}
- {id: 1, label: ARM_B, length: 0.18364674330334346, volume: 0.1076513847598185, height: 0.9013104013104013}
- {id: 2, label: BODY, length: 0.07750460685151606, volume: 0.20904396808011266, height: 0.668918918918919}
- {id: 3, label: LEG_A, length: 0.22723962985334226, volume: 0.23517446409012674,
  height: 0.2837837837837838}
- {id: 4, label: UNLABELED, length: 0.015365346490371672, volume: 0.006102331403536223,
  height: 0.7852852852852853}
- {id: 5, label: HEAD, length: 0.07600290149362768, volume: 0.10874667501173525, height: 0.8980051480051479}
- {id: 6, label: ARM_A, length: 0.17937785368141054, volume: 0.08637145986543578,
  height: 0.7790062790062788}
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
