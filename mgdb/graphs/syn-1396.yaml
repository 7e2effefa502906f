id: syn-1396
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02617122787836924, volume: 0.0010665244634048795,
  height: 0.5666666666666665}
- {id: 1, label: ARM_B, length: 0.16736692162090527, volume: 0.10011998400213305,
  height: 0.7338638373121134}
- {id: 2, label: LEG_B, length: 0.2188441106397169, volume: 0.23690174643380885, height: 0.3943376068376068}
- {id: 3, label: BODY, length: 0.07631921380942926, volume: 0.20383948806825758, height: 0.6797385620915033}
- {id: 4, label: LEG_A, length: 0.2407316092262293, volume: 0.2555659245433942, height: 0.25393162393162394}
- {id: 5, label: HEAD, length: 0.07702876732607553, volume: 0.10625249966671112, height: 0.9030448717948717}
- {id: 6, label: ARM_A, length: 0.1673669216209053, volume: 0.09505399280095987, height: 0.733863837312113}
- {id: 7, label: UNLABELED, length: 0.026171227878369244, volume: 0.0011998400213304894,
  height: 0.5666666666666665}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
