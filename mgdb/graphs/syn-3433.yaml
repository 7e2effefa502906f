id: syn-3433
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.15660965211601466, volume: 0.11115061026187936,
  height: 0.7048192771084337}
- {id: 1, label: BODY, length: 0.071684960994484, volume: 0.1360350752458822, height: 0.6749665327978581}
- {id: 2, label: HEAD, length: 0.09662064888942506, volume: 0.14492238416874034, height: 0.8909321496512366}
- {id: 3, label: ARM_A, length: 0.181036967398826, volume: 0.12489631472923332, height: 0.6788403614457832}
- {id: 4, label: LEG_A, length: 0.2784055527344021, volume: 0.29547339732195754, height: 0.28857247170500183}
- {id: 5, label: LEG_A, length: 0.06906134652182858, volume: 0.10374451949283091,
  height: 0.5610132839048502}
- {id: 6, label: LEG_B, length: 0.14658087134501965, volume: 0.08377769877947625,
  height: 0.40490533562822717}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
