id: syn-2218
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02446141012219978, volume: 0.0007905706482679315,
  height: 0.9840686274509803}
- {id: 1, label: ARM_B, length: 0.1964098407918717, volume: 0.10859565904844042, height: 0.7831253713606654}
- {id: 2, label: BODY, length: 0.06002786487269574, volume: 0.1332470892626132, height: 0.5305429864253395}
- {id: 3, label: LEG_B, length: 0.22009619709982856, volume: 0.2749748454793733, height: 0.252262443438914}
- {id: 4, label: HEAD, length: 0.09729567762039552, volume: 0.12368837142446457, height: 0.7712418300653596}
- {id: 5, label: LEG_A, length: 0.21094888870762932, volume: 0.25808538163001293,
  height: 0.24060457516339873}
- {id: 6, label: ARM_A, length: 0.19076012078537954, volume: 0.10061808250682765,
  height: 0.596078431372549}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [4, 6]
