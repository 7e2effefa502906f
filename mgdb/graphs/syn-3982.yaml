id: syn-3982
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4230
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4230
nodes:
- {id: 0, label: LEG_A, length: 0.043544886069094374, volume: 0.09775395610005104,
  height: 0.5064102564102564}
- {id: 1, label: BODY, length: 0.09594150882363668, volume: 0.20342011230219503, height: 0.6487713675213675}
- {id: 2, label: BODY_LEGS, length: 0.040260872955347346, volume: 0.07044410413476264,
  height: 0.4166666666666666}
- {id: 3, label: LEG_A, length: 0.07811768145870936, volume: 0.05385400714650332,
  height: 0.5236686390532544}
- {id: 4, label: LEG_B, length: 0.17439136287630477, volume: 0.11140888208269527,
  height: 0.1593406593406593}
- {id: 5, label: LEG_B, length: 0.1771294923592073, volume: 0.10324144971924452, height: 0.17055167055167053}
- {id: 6, label: ARM_A, length: 0.10904513606171193, volume: 0.07618683001531394,
  height: 0.6543489190548012}
- {id: 7, label: HEAD_UPARM, length: 0.10674449069315994, volume: 0.17419601837672283,
  height: 0.8900759734093066}
- {id: 8, label: ARM_B, length: 0.1748245687028282, volume: 0.10949464012251149, height: 0.6694608809993424}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 6]
- [1, 7]
- [1, 8]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [6, 7]
- [6, 8]
- [7, 8]
