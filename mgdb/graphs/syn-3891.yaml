id: syn-3891
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1500
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1500
nodes:
- {id: 0, label: LEG_B, length: 0.22707306931788737, volume: 0.15616613418530353,
  height: 0.22966507177033488}
- {id: 1, label: ARM_B, length: 0.1407959901142118, volume: 0.10594249201277955, height: 0.7331478045763758}
- {id: 2, label: BODY_LEGS, length: 0.15298448917626845, volume: 0.32715654952076684,
  height: 0.624155844155844}
- {id: 3, label: HEAD_UPARM, length: 0.11043881655201797, volume: 0.15961661341853037,
  height: 0.9127435064935064}
- {id: 4, label: LEG_A, length: 0.23529476703980468, volume: 0.15105431309904155,
  height: 0.21655844155844156}
- {id: 5, label: ARM_A, length: 0.1334128677998098, volume: 0.1000638977635783, height: 0.6691558441558443}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
