id: syn-4538
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_B, length: 0.19413732252293386, volume: 0.1145072179647122, height: 0.7601731601731604}
- {id: 1, label: BODY_LEGS, length: 0.13540255397805476, volume: 0.34566031010515064,
  height: 0.5710144927536233}
- {id: 2, label: BODY, length: 0.024147741007199273, volume: 0.0173765817144894, height: 0.7523809523809524}
- {id: 3, label: HEAD, length: 0.07075999901924888, volume: 0.11352700053466408, height: 0.871062271062271}
- {id: 4, label: LEG_B, length: 0.1854117485529549, volume: 0.1563892354304046, height: 0.1872503840245776}
- {id: 5, label: LEG_A, length: 0.1905845582479711, volume: 0.15469613259668513, height: 0.20607553366174053}
- {id: 6, label: ARM_A, length: 0.19955607667163713, volume: 0.09784352165389416,
  height: 0.9008210180623979}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
