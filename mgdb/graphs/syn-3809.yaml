id: syn-3809
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1770
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1770
nodes:
- {id: 0, label: ARM_A, length: 0.1491669301794657, volume: 0.08905885403163079, height: 0.7477477477477478}
- {id: 1, label: BODY, length: 0.022695447506441032, volume: 0.019834067928441793,
  height: 0.8175675675675675}
- {id: 2, label: HEAD, length: 0.07985252717975803, volume: 0.1075965776510241, height: 0.918918918918919}
- {id: 3, label: BODY_LEGS, length: 0.1798003563713436, volume: 0.3977184340160746,
  height: 0.6147039897039897}
- {id: 4, label: LEG_A, length: 0.2174254545700663, volume: 0.134171635986518, height: 0.19740328563857973}
- {id: 5, label: ARM_B, length: 0.13215900567026426, volume: 0.10565206118745138,
  height: 0.7361927144535839}
- {id: 6, label: LEG_B, length: 0.218900278522661, volume: 0.14596836919885922, height: 0.21091679915209327}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
