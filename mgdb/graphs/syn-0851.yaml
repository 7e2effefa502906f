id: syn-0851
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: pose
  name: hands_clasped
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
nodes:
- {id: 0, label: ARM_C, length: 0.25738823142730516, volume: 0.2024447421299397, height: 0.8032945736434108}
- {id: 1, label: LEG_B, length: 0.2504093845889211, volume: 0.23191560616208973, height: 0.2602657004830917}
- {id: 2, label: LOWBODY, length: 0.0470219023938183, volume: 0.05115539182853315,
  height: 0.7055555555555555}
- {id: 3, label: BODY, length: 0.046596655161071046, volume: 0.029135967849966506,
  height: 0.8708333333333332}
- {id: 4, label: LOWBODY, length: 0.04960660441271162, volume: 0.11319490957803079,
  height: 0.638888888888889}
- {id: 5, label: LOWBODY, length: 0.038954219400206845, volume: 0.03826188881446751,
  height: 0.7586805555555555}
- {id: 6, label: UNLABELED, length: 0.015064747356304099, volume: 0.0056932350971198925,
  height: 0.8425925925925924}
- {id: 7, label: HEAD, length: 0.04777894408780557, volume: 0.10691560616208974, height: 0.9305555555555555}
- {id: 8, label: LEG_A, length: 0.24717931117185624, volume: 0.22128265237776287,
  height: 0.2602657004830917}
edges:
- [0, 5]
- [0, 6]
- [1, 4]
- [1, 8]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 6]
- [6, 7]
