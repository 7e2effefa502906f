id: syn-4564
topology: BODY+BODY_ARM+BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 915
nodes:
- {id: 0, label: LEG_A, length: 0.12666197890370196, volume: 0.07126377851832863,
  height: 0.22763480392156868}
- {id: 1, label: LEG_A, length: 0.13806645502377343, volume: 0.059301033922925746,
  height: 0.04384531590413943}
- {id: 2, label: BODY_ARM, length: 0.11921386387666301, volume: 0.12082372041356919,
  height: 0.6169467787114846}
- {id: 3, label: UNLABELED, length: 0.044082557753280606, volume: 0.004614201486798257,
  height: 0.10947712418300654}
- {id: 4, label: BODY, length: 0.030857972764881385, volume: 0.03887891993505939,
  height: 0.5955882352941175}
- {id: 5, label: HEAD_BODY_ARMS, length: 0.18589817977138312, volume: 0.33418781509014783,
  height: 0.8157993966817497}
- {id: 6, label: BODY_LEGS, length: 0.11321893890595049, volume: 0.21105699393317953,
  height: 0.44914215686274517}
- {id: 7, label: LEG_B, length: 0.1391134744417033, volume: 0.07510894642399385, height: 0.21323529411764705}
- {id: 8, label: LOWARM_A, length: 0.10288657855866279, volume: 0.08476459027599761,
  height: 0.6217948717948718}
edges:
- [0, 1]
- [0, 3]
- [0, 6]
- [0, 7]
- [1, 3]
- [1, 7]
- [2, 4]
- [2, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [6, 7]
- [6, 8]
