id: syn-2451
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+lunge_l+lunge_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: lunge_l
  left_arm_pose: lunge_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.0972510404174138, volume: 0.07689413889097887,
  height: 0.604044117647059}
- {id: 1, label: BODY, length: 0.06660351980026288, volume: 0.044014746821157184,
  height: 0.713235294117647}
- {id: 2, label: ARM_B, length: 0.0698584372502404, volume: 0.06259875103453466, height: 0.7843137254901962}
- {id: 3, label: UNLABELED, length: 0.013580016112056486, volume: 0.005943871792942594,
  height: 0.7352941176470589}
- {id: 4, label: LEG_B, length: 0.18751826691266213, volume: 0.2135279512452036, height: 0.27841812400635924}
- {id: 5, label: LOWBODY, length: 0.06277452162707206, volume: 0.12482130765179449,
  height: 0.6108193277310925}
- {id: 6, label: HEAD, length: 0.08543213758127027, volume: 0.13151756827928676, height: 0.8668730650154799}
- {id: 7, label: LEG_A, length: 0.19841258524967648, volume: 0.23151004439094128,
  height: 0.26593137254901966}
- {id: 8, label: ARM_A, length: 0.15260425188042118, volume: 0.10571063125423222,
  height: 0.8509803921568626}
- {id: 9, label: UNLABELED, length: 0.016966188257816785, volume: 0.0009028666014596346,
  height: 0.9007352941176471}
- {id: 10, label: UNLABELED, length: 0.015425203873621892, volume: 0.0006019110676397563,
  height: 0.9080882352941178}
- {id: 11, label: UNLABELED, length: 0.011704938473893482, volume: 0.0006771499510947259,
  height: 0.9019607843137255}
- {id: 12, label: UNLABELED, length: 0.021868892563592035, volume: 0.0012790610187344822,
  height: 0.8882352941176471}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [8, 9]
- [8, 11]
- [9, 11]
- [10, 11]
- [10, 12]
- [11, 12]
