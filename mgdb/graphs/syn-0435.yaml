id: syn-0435
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.10982639410841348, volume: 0.02073578595317726,
  height: 0.9832327297116031}
- {id: 1, label: ARM_B, length: 0.06643382117371083, volume: 0.07435897435897436,
  height: 0.8826291079812206}
- {id: 2, label: HEAD, length: 0.12512157765669069, volume: 0.13333333333333336, height: 0.9379001280409731}
- {id: 3, label: LEG_B, length: 0.22869737669839654, volume: 0.2335562987736901, height: 0.30434272300469484}
- {id: 4, label: BODY, length: 0.07406437947701573, volume: 0.2121516164994426, height: 0.6965962441314555}
- {id: 5, label: UNLABELED, length: 0.013329034017199396, volume: 0.006911928651059087,
  height: 0.8169014084507042}
- {id: 6, label: LEG_A, length: 0.22828051142222983, volume: 0.22853957636566333,
  height: 0.27603499786598373}
- {id: 7, label: ARM_A, length: 0.15424690544634362, volume: 0.09041248606465999,
  height: 0.8183584264205925}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
