id: syn-4537
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 375
nodes:
- {id: 0, label: UNLABELED, length: 0.044725482364385366, volume: 0.004128053917438921,
  height: 0.819327731092437}
- {id: 1, label: LEG_B, length: 0.05867819331603093, volume: 0.021482729570345405,
  height: 0.8101604278074866}
- {id: 2, label: UNLABELED, length: 0.03172575799858402, volume: 0.004549283909014322,
  height: 0.8487394957983191}
- {id: 3, label: ARM_B, length: 0.11650843642521816, volume: 0.09267059814658804,
  height: 0.8630514705882353}
- {id: 4, label: LEG_A, length: 0.13815788733733336, volume: 0.2024431339511373, height: 0.6770833333333334}
- {id: 5, label: LEG_B, length: 0.05295512024903179, volume: 0.04254422914911542,
  height: 0.7661764705882353}
- {id: 6, label: ARM_A, length: 0.16738146878607443, volume: 0.10724515585509689,
  height: 0.7204520697167756}
- {id: 7, label: HEAD, length: 0.08202278973877589, volume: 0.12342038753159223, height: 0.9030987394957982}
- {id: 8, label: BODY, length: 0.07614221465773507, volume: 0.1561078348778433, height: 0.6942873303167422}
- {id: 9, label: LEG_A, length: 0.23170264912683097, volume: 0.24540859309182816,
  height: 0.3088235294117648}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 6]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 8]
- [4, 9]
- [6, 7]
- [6, 8]
- [7, 8]
- [8, 9]
