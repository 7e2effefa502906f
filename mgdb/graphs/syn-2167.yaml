id: syn-2167
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 2
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.03939950182900492, volume: 0.0029682624248420736,
  height: 0.5328947368421053}
- {id: 1, label: ARM_A, length: 0.15108240794262823, volume: 0.09064616789710024,
  height: 0.7262145748987853}
- {id: 2, label: UNLABELED, length: 0.019810445589496975, volume: 0.0005327650506126798,
  height: 0.5592105263157895}
- {id: 3, label: LEG_B, length: 0.27517033688406184, volume: 0.22467463277266156,
  height: 0.253452780888391}
- {id: 4, label: BODY, length: 0.06656260732391107, volume: 0.05449425374838268, height: 0.6734449760765548}
- {id: 5, label: LOWARM_A, length: 0.06017764231323668, volume: 0.1163711089123982,
  height: 0.6973684210526316}
- {id: 6, label: LOWBODY, length: 0.025740805811234217, volume: 0.040642362432453005,
  height: 0.5903508771929824}
- {id: 7, label: HEAD_UPARM, length: 0.12196882533991395, volume: 0.23867874267448055,
  height: 0.8734335839598995}
- {id: 8, label: LEG_A, length: 0.24008742696651197, volume: 0.23099170408706904,
  height: 0.28958065896448426}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 7]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 8]
