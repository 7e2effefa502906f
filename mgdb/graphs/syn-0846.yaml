id: syn-0846
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.15430721680158593, volume: 0.0950738480587247, height: 0.862670773118534}
- {id: 1, label: BODY, length: 0.06584041259453866, volume: 0.04041744052356947, height: 0.7458117575388364}
- {id: 2, label: LOWBODY, length: 0.06445844424827911, volume: 0.14884584770496154,
  height: 0.6435952107593897}
- {id: 3, label: LEG_B, length: 0.24946971198756387, volume: 0.2631997877421067, height: 0.27398720682302774}
- {id: 4, label: HEAD, length: 0.07793301941440539, volume: 0.12655876890421863, height: 0.8867270788912579}
- {id: 5, label: ARM_A, length: 0.15783520149191851, volume: 0.0963120191032104, height: 0.862670773118534}
- {id: 6, label: LEG_A, length: 0.2301559934617085, volume: 0.22959228796320863, height: 0.2828540225700764}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 6]
- [4, 5]
