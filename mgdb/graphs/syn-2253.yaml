id: syn-2253
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.020728155087344442, volume: 0.0011413787855729723,
  height: 0.8991452991452991}
- {id: 1, label: ARM_B, length: 0.15126987678316894, volume: 0.0947344392025567, height: 0.8683484973807555}
- {id: 2, label: UNLABELED, length: 0.02099717882425797, volume: 0.000989194947496576,
  height: 0.9170940170940172}
- {id: 3, label: LEG_B, length: 0.20993356837595095, volume: 0.24577689849338002,
  height: 0.40364265364265367}
- {id: 4, label: BODY, length: 0.0665306247179413, volume: 0.036371937300258714, height: 0.7700854700854699}
- {id: 5, label: LOWBODY, length: 0.06413520474962471, volume: 0.15751027240907017,
  height: 0.666951566951567}
- {id: 6, label: HEAD, length: 0.07753617635695435, volume: 0.1277583320651347, height: 0.8903133903133903}
- {id: 7, label: ARM_A, length: 0.15189929482932218, volume: 0.09344087657890733,
  height: 0.8697916666666666}
- {id: 8, label: LEG_A, length: 0.20073115101125447, volume: 0.24060264799878253,
  height: 0.2701400254591743}
- {id: 9, label: UNLABELED, length: 0.01887915942380315, volume: 0.0007609191903819815,
  height: 0.9179487179487179}
- {id: 10, label: UNLABELED, length: 0.017359609840377595, volume: 0.0009131030284583778,
  height: 0.8999999999999998}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 7]
- [3, 5]
- [3, 8]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 9]
- [7, 10]
- [9, 10]
