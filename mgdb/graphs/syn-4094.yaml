id: syn-4094
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM*2/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 90
nodes:
- {id: 0, label: LOWARM_B, length: 0.1048359718122543, volume: 0.07404213379327337,
  height: 0.5833333333333334}
- {id: 1, label: UNLABELED, length: 0.012691577928343585, volume: 0.003203153874584206,
  height: 0.68}
- {id: 2, label: ARM_B, length: 0.08425885832515828, volume: 0.09708020204509056,
  height: 0.7724444444444444}
- {id: 3, label: LOWBODY, length: 0.05121972302746366, volume: 0.025502032770728104,
  height: 0.6872222222222223}
- {id: 4, label: LOWBODY, length: 0.036603906585045726, volume: 0.029444376000985588,
  height: 0.6520634920634921}
- {id: 5, label: LOWBODY, length: 0.017465325246313612, volume: 0.012073426142663546,
  height: 0.628148148148148}
- {id: 6, label: BODY, length: 0.02166587874543283, volume: 0.03006036713071332, height: 0.7655555555555557}
- {id: 7, label: HEAD_UPARM, length: 0.0880896985063623, volume: 0.17297030922754714,
  height: 0.8933333333333332}
- {id: 8, label: LEG_B, length: 0.17247737526316292, volume: 0.09855858075643711,
  height: 0.1513978494623656}
- {id: 9, label: UNLABELED, length: 0.014117761452974532, volume: 0.0085006775902427,
  height: 0.6266666666666666}
- {id: 10, label: LOWBODY, length: 0.04069119644374393, volume: 0.043242577306886784,
  height: 0.6877777777777778}
- {id: 11, label: LOWBODY, length: 0.018604911861519156, volume: 0.015153381791302205,
  height: 0.5933333333333333}
- {id: 12, label: LEG_A, length: 0.16688293329103385, volume: 0.09252186768510534,
  height: 0.19428571428571428}
- {id: 13, label: BODY_LEGS, length: 0.09028575532828356, volume: 0.18393495133670076,
  height: 0.45999999999999996}
- {id: 14, label: ARM_A, length: 0.04169697413158294, volume: 0.061968707650609835,
  height: 0.7427777777777776}
- {id: 15, label: LOWARM_A, length: 0.038412152051324824, volume: 0.051743254897129484,
  height: 0.6283333333333333}
edges:
- [0, 1]
- [0, 4]
- [0, 11]
- [0, 13]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 9]
- [5, 11]
- [6, 7]
- [6, 10]
- [6, 14]
- [8, 12]
- [8, 13]
- [9, 10]
- [9, 11]
- [9, 15]
- [10, 14]
- [10, 15]
- [11, 13]
- [12, 13]
