id: syn-4329
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 630
nodes:
- {id: 0, label: ARM_B, length: 0.152014162928546, volume: 0.09635974304068523, height: 0.7374517374517374}
- {id: 1, label: BODY, length: 0.02717604919772396, volume: 0.02040559264390981, height: 0.7905405405405405}
- {id: 2, label: BODY_LEGS, length: 0.27089324131240194, volume: 0.13591132384431287,
  height: 0.11176040905770634}
- {id: 3, label: BODY_LEGS, length: 0.2884730626834841, volume: 0.5237435445270185,
  height: 0.5}
- {id: 4, label: HEAD_UPARM, length: 0.10449269443055001, volume: 0.14472855523365663,
  height: 0.9054054054054052}
- {id: 5, label: ARM_A, length: 0.15695078944729396, volume: 0.07885124071041694,
  height: 0.6776061776061778}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
