id: syn-4342
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:1020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 1020
nodes:
- {id: 0, label: UNLABELED, length: 0.02882085555432828, volume: 0.001184834123222749,
  height: 0.5567129629629629}
- {id: 1, label: ARM_A, length: 0.13666416608113882, volume: 0.10966298051606109,
  height: 0.7022306397306396}
- {id: 2, label: LEG_A, length: 0.24766456530727246, volume: 0.17535545023696683,
  height: 0.22199074074074077}
- {id: 3, label: LOWBODY, length: 0.1250091612030206, volume: 0.2806740389678778,
  height: 0.625}
- {id: 4, label: LEG_B, length: 0.22152356952902383, volume: 0.17943654555028962,
  height: 0.2431841563786008}
- {id: 5, label: BODY, length: 0.018930865735485795, volume: 0.01263823064770932,
  height: 0.7762345679012346}
- {id: 6, label: HEAD_UPARM, length: 0.1019769686841378, volume: 0.17469720905739863,
  height: 0.8958333333333334}
- {id: 7, label: ARM_B, length: 0.11940984790559249, volume: 0.06635071090047394,
  height: 0.7291666666666665}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
