id: syn-3442
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.027055329276777073, volume: 0.0018420729460886652,
  height: 0.8496240601503758}
- {id: 1, label: UNLABELED, length: 0.02233942098087716, volume: 0.001535060788407221,
  height: 0.8662280701754386}
- {id: 2, label: ARM_B, length: 0.15263948953019593, volume: 0.10027017069875968,
  height: 0.8606811145510836}
- {id: 3, label: LEG_B, length: 0.20184729141610683, volume: 0.239162470833845, height: 0.2963386727688788}
- {id: 4, label: HEAD, length: 0.10780161721785896, volume: 0.15522534692373818, height: 0.9152631578947368}
- {id: 5, label: BODY, length: 0.06575021263658588, volume: 0.15921650497359696, height: 0.6654135338345865}
- {id: 6, label: LEG_A, length: 0.21756785526611597, volume: 0.2398378975807442, height: 0.26651186790505665}
- {id: 7, label: ARM_A, length: 0.15560403341782805, volume: 0.1001473658356871, height: 0.8610681114551082}
- {id: 8, label: UNLABELED, length: 0.022339420980877166, volume: 0.0009210364730443326,
  height: 0.8662280701754386}
- {id: 9, label: UNLABELED, length: 0.027055329276777073, volume: 0.0018420729460886652,
  height: 0.8496240601503758}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
