id: syn-4456
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_B, length: 0.1563008815745561, volume: 0.0988983158161327, height: 0.6280193236714977}
- {id: 1, label: HEAD_UPARM, length: 0.09524426347903835, volume: 0.16563251867797896,
  height: 0.8768115942028984}
- {id: 2, label: UNLABELED, length: 0.015058856196100447, volume: 0.009750538179055338,
  height: 0.7391304347826088}
- {id: 3, label: BODY, length: 0.08743176359969741, volume: 0.16955806002279344, height: 0.6231884057971014}
- {id: 4, label: LEG_A, length: 0.24325160126993184, volume: 0.22755476763327845,
  height: 0.25400457665903886}
- {id: 5, label: ARM_A, length: 0.15443598978229325, volume: 0.12055210839559326,
  height: 0.5730676328502416}
- {id: 6, label: LEG_A, length: 0.049962833957469324, volume: 0.08661517031784223,
  height: 0.47101449275362317}
- {id: 7, label: LEG_B, length: 0.19831381014091332, volume: 0.12143852095732556,
  height: 0.20430107526881713}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
