id: syn-0918
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c4
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 0
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14508950582446692, volume: 0.07969173441734416,
  height: 0.8252314814814814}
- {id: 1, label: HEAD_UPARM, length: 0.06566541698896927, volume: 0.13643292682926828,
  height: 0.9166666666666667}
- {id: 2, label: BODY, length: 0.04492433470990157, volume: 0.024305555555555552,
  height: 0.8738095238095238}
- {id: 3, label: LOWBODY, length: 0.07844615063377476, volume: 0.1926659891598916,
  height: 0.6591435185185186}
- {id: 4, label: UNLABELED, length: 0.01739194953621999, volume: 0.008553523035230352,
  height: 0.7808641975308641}
- {id: 5, label: LOWBODY, length: 0.016444967194871322, volume: 0.012110433604336043,
  height: 0.8179012345679013}
- {id: 6, label: LEG_B, length: 0.22983515382492192, volume: 0.22391598915989158,
  height: 0.2665805340223945}
- {id: 7, label: ARM_A, length: 0.11787022070611342, volume: 0.09993224932249323,
  height: 0.839351851851852}
- {id: 8, label: LEG_A, length: 0.21890132432381568, volume: 0.21756436314363142,
  height: 0.24631734006734002}
- {id: 9, label: UNLABELED, length: 0.02951954073624644, volume: 0.0008468834688346884,
  height: 0.9194444444444444}
- {id: 10, label: UNLABELED, length: 0.03591143552069879, volume: 0.003980352303523035,
  height: 0.8967592592592594}
edges:
- [0, 3]
- [0, 4]
- [0, 7]
- [0, 10]
- [1, 2]
- [1, 5]
- [2, 5]
- [2, 9]
- [2, 10]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 8]
- [7, 10]
- [9, 10]
