id: syn-1049
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c4
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: kick_r
nodes:
- {id: 0, label: HEAD, length: 0.07699286956164268, volume: 0.022164276401564532,
  height: 0.9374814814814814}
- {id: 1, label: ARM_B, length: 0.08013196382217191, volume: 0.09030856149500217,
  height: 0.8408888888888887}
- {id: 2, label: LOWARM_B, length: 0.07922886588697275, volume: 0.0378096479791395,
  height: 0.9763888888888888}
- {id: 3, label: LEG_B, length: 0.18863444031358517, volume: 0.22920469361147325,
  height: 0.40493827160493834}
- {id: 4, label: HEAD, length: 0.06515037311488409, volume: 0.05875706214689264, height: 0.8730158730158729}
- {id: 5, label: BODY, length: 0.06695857282051004, volume: 0.1744458930899609, height: 0.6669629629629629}
- {id: 6, label: LEG_A, length: 0.20654921520944586, volume: 0.24876140808344194,
  height: 0.26824691358024677}
- {id: 7, label: HEAD, length: 0.07699286956164267, volume: 0.01981747066492829, height: 0.9374814814814815}
- {id: 8, label: ARM_A, length: 0.0801319638221719, volume: 0.0853541938287701, height: 0.8408888888888887}
- {id: 9, label: LOWARM_A, length: 0.07922886588697275, volume: 0.033376792698826596,
  height: 0.9763888888888888}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 7]
- [0, 9]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 8]
- [2, 4]
- [2, 7]
- [2, 9]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [4, 8]
- [4, 9]
- [5, 6]
- [5, 8]
- [7, 8]
- [7, 9]
- [8, 9]
