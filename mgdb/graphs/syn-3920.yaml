id: syn-3920
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2370
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2370
nodes:
- {id: 0, label: BODY_LEGS, length: 0.31587278219163417, volume: 0.18048214515921102,
  height: 0.15068493150684928}
- {id: 1, label: BODY_LEGS, length: 0.22628971616432264, volume: 0.4754415366765502,
  height: 0.5410958904109587}
- {id: 2, label: ARM_A, length: 0.13606423747834218, volume: 0.09127239912337243,
  height: 0.7173756308579666}
- {id: 3, label: BODY, length: 0.016511213468134396, volume: 0.013665076704911691,
  height: 0.7945205479452054}
- {id: 4, label: HEAD_UPARM, length: 0.1067328666717636, volume: 0.14206523140389324,
  height: 0.904109589041096}
- {id: 5, label: ARM_B, length: 0.19852918402580308, volume: 0.09707361093206135,
  height: 0.757639620653319}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
