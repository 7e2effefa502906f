id: syn-0510
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1803654102422367, volume: 0.1081864822663395, height: 0.8480697384806974}
- {id: 1, label: LEG_B, length: 0.22658080963254165, volume: 0.23466428730760652,
  height: 0.40367765025299274}
- {id: 2, label: BODY, length: 0.0712007546972682, volume: 0.1704215926834709, height: 0.6784083496412262}
- {id: 3, label: HEAD, length: 0.08569772308048015, volume: 0.12157037697970109, height: 0.896404109589041}
- {id: 4, label: LEG_A, length: 0.25578989210523656, volume: 0.2574169083203212, height: 0.263285728164772}
- {id: 5, label: ARM_A, length: 0.18036541024223668, volume: 0.10774035244256078,
  height: 0.8480697384806974}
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
