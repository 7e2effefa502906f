id: syn-4023
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 960
nodes:
- {id: 0, label: LEG_A, length: 0.15856605070809218, volume: 0.14229144667370644,
  height: 0.34523809523809523}
- {id: 1, label: LEG_B, length: 0.05667589005034127, volume: 0.02719112988384372,
  height: 0.060606060606060635}
- {id: 2, label: BODY_LEGS, length: 0.12456549867838931, volume: 0.32919746568109826,
  height: 0.6838235294117647}
- {id: 3, label: UNLABELED, length: 0.02634857842307718, volume: 0.008315733896515312,
  height: 0.14460784313725492}
- {id: 4, label: LEG_A, length: 0.16349692468865454, volume: 0.16090285110876454,
  height: 0.35766806722689076}
- {id: 5, label: LEG_B, length: 0.026935158350215472, volume: 0.011747624076029566,
  height: 0.14411764705882352}
- {id: 6, label: ARM_B, length: 0.17194943524006082, volume: 0.10929250263991552,
  height: 0.7906862745098039}
- {id: 7, label: BODY, length: 0.01912671120043988, volume: 0.015179514255543822,
  height: 0.8345588235294118}
- {id: 8, label: HEAD, length: 0.06861824182669868, volume: 0.10810454065469906, height: 0.9264705882352942}
- {id: 9, label: ARM_A, length: 0.18371751083403062, volume: 0.08777719112988384,
  height: 0.718627450980392}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [6, 7]
- [7, 8]
- [7, 9]
- [8, 9]
