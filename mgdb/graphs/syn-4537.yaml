id: syn-4537
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 15
nodes:
- {id: 0, label: UNLABELED, length: 0.02570177639127788, volume: 0.0010598834128245894,
  height: 0.7238095238095238}
- {id: 1, label: ARM_A, length: 0.19193512859759723, volume: 0.11764705882352941,
  height: 0.7987394957983194}
- {id: 2, label: BODY_LEGS, length: 0.11637794816795703, volume: 0.3242360007065889,
  height: 0.6071428571428572}
- {id: 3, label: LEG_B, length: 0.16873615604550096, volume: 0.15606783253842077,
  height: 0.22872503840245775}
- {id: 4, label: BODY, length: 0.01986066224030605, volume: 0.0196078431372549, height: 0.7916666666666666}
- {id: 5, label: HEAD, length: 0.12256451478523314, volume: 0.13398692810457516, height: 0.9175324675324673}
- {id: 6, label: LEG_A, length: 0.1992477164000886, volume: 0.1523582405935347, height: 0.22198879551820727}
- {id: 7, label: ARM_A, length: 0.03801655730578706, volume: 0.053524112347641754,
  height: 0.8448979591836735}
- {id: 8, label: ARM_B, length: 0.1175595400662519, volume: 0.04151210033562975, height: 0.9318181818181821}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
- [5, 8]
- [7, 8]
