id: syn-3783
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1020
nodes:
- {id: 0, label: LEG_B, length: 0.32463329928977686, volume: 0.25424158014687265,
  height: 0.2583219954648526}
- {id: 1, label: BODY_ARM, length: 0.08930454720143427, volume: 0.17801975183590782,
  height: 0.665982905982906}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.13803118488341978, volume: 0.215244365662193,
  height: 0.8733333333333334}
- {id: 3, label: LEG_A, length: 0.30441563252394727, volume: 0.24398581919473286,
  height: 0.2687470449172576}
- {id: 4, label: ARM_A, length: 0.14361533610142188, volume: 0.10850848316029375,
  height: 0.68}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
