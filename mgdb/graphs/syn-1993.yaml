id: syn-1993
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.10699479959698746, volume: 0.09715777262180975,
  height: 0.8499999999999998}
- {id: 1, label: HEAD, length: 0.05655400274619934, volume: 0.014211136890951276,
  height: 0.9543486816214087}
- {id: 2, label: LOWARM_A, length: 0.053612182972097626, volume: 0.020204949729311677,
  height: 0.9803227075954349}
- {id: 3, label: LEG_B, length: 0.21578014777984914, volume: 0.24313611755607112,
  height: 0.401360544217687}
- {id: 4, label: HEAD, length: 0.08738813631914628, volume: 0.11069218870842999, height: 0.8624338624338623}
- {id: 5, label: BODY, length: 0.06594731880777271, volume: 0.16347641144624903, height: 0.6503496503496503}
- {id: 6, label: LEG_A, length: 0.23580626968073018, volume: 0.24574632637277646,
  height: 0.26330532212885155}
- {id: 7, label: ARM_A, length: 0.17791714209721726, volume: 0.10537509667440062,
  height: 0.8225108225108223}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
