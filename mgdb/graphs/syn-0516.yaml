id: syn-0516
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.16112386154624908, volume: 0.10352914898369443,
  height: 0.7644927536231884}
- {id: 1, label: LEG_B, length: 0.2587499594866929, volume: 0.23464373464373464, height: 0.2605218855218855}
- {id: 2, label: BODY, length: 0.08222545277965741, volume: 0.2048246593701139, height: 0.6669753086419755}
- {id: 3, label: HEAD, length: 0.08836737440207736, volume: 0.12195666741121285, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.25483726937136897, volume: 0.23118159481795844,
  height: 0.27789069557362245}
- {id: 5, label: ARM_A, length: 0.1546960824139543, volume: 0.10386419477328568, height: 0.7669082125603864}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
