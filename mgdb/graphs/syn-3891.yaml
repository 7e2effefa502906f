id: syn-3891
topology: ARM*2+BODY+BODY_UPARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1590
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1590
nodes:
- {id: 0, label: ARM_B, length: 0.18184925858344902, volume: 0.10737652341244387,
  height: 0.6790540540540542}
- {id: 1, label: LEG_A, length: 0.2408228468895228, volume: 0.2347658755612572, height: 0.2663288288288289}
- {id: 2, label: BODY_UPARM, length: 0.08918223636938032, volume: 0.1816549069916613,
  height: 0.722972972972973}
- {id: 3, label: HEAD_UPARM, length: 0.08378636433674388, volume: 0.1296985246953175,
  height: 0.9121621621621623}
- {id: 4, label: BODY, length: 0.019096304144835992, volume: 0.019756254008980116,
  height: 0.6013513513513513}
- {id: 5, label: LEG_A, length: 0.07133567469248502, volume: 0.10968569595894805,
  height: 0.5191441441441442}
- {id: 6, label: ARM_A, length: 0.13691348892078242, volume: 0.0976266837716485, height: 0.585995085995086}
- {id: 7, label: LEG_B, length: 0.17701382606280047, volume: 0.11943553559974343,
  height: 0.2775096525096525}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
