id: syn-3381
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 0
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16935059038096395, volume: 0.16587513031391174,
  height: 0.7544273907910273}
- {id: 1, label: LEG_B, length: 0.2269184613018592, volume: 0.1919958299548245, height: 0.2938311688311689}
- {id: 2, label: UNLABELED, length: 0.010737671558346975, volume: 0.005270473763465771,
  height: 0.6103896103896104}
- {id: 3, label: LOWBODY, length: 0.017313125644233367, volume: 0.019402293524846518,
  height: 0.6428571428571428}
- {id: 4, label: HEAD, length: 0.0782282865230992, volume: 0.12434843044132979, height: 0.9172077922077921}
- {id: 5, label: UNLABELED, length: 0.009165175965704013, volume: 0.006255067763234101,
  height: 0.8225108225108226}
- {id: 6, label: LEG_A, length: 0.2299830469165296, volume: 0.2035792887756284, height: 0.28677445003975616}
- {id: 7, label: ARM_A, length: 0.1965477398096149, volume: 0.1827290628981814, height: 0.8064935064935065}
- {id: 8, label: BODY, length: 0.06175590189964871, volume: 0.10054442256457778, height: 0.7402597402597403}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 7]
- [3, 8]
- [4, 5]
- [5, 7]
- [5, 8]
- [7, 8]
