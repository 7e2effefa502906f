id: syn-0218
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19103628634776643, volume: 0.1501552795031056, height: 0.6836228287841192}
- {id: 1, label: LEG_B, length: 0.21907235857266924, volume: 0.19596273291925467,
  height: 0.23461538461538461}
- {id: 2, label: LOWBODY, length: 0.015922826343324564, volume: 0.010869565217391304,
  height: 0.49401709401709404}
- {id: 3, label: BODY, length: 0.07907848080264603, volume: 0.19394409937888196, height: 0.6316239316239316}
- {id: 4, label: LOWARM_A, length: 0.022835117839182396, volume: 0.02531055900621118,
  height: 0.4935897435897435}
- {id: 5, label: HEAD, length: 0.0764887247246664, volume: 0.10527950310559006, height: 0.8907692307692306}
- {id: 6, label: ARM_A, length: 0.1844710363891434, volume: 0.1343167701863354, height: 0.6807692307692308}
- {id: 7, label: LEG_A, length: 0.21109516898060154, volume: 0.18416149068322982,
  height: 0.23905325443786976}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
