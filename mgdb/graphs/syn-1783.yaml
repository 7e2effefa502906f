id: syn-1783
topology: ARM*2+BODY+BODY_LEGS+BODY_UPARM+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: full~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 0
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.03138529392595447, volume: 0.0015242535640634808,
  height: 0.6342105263157894}
- {id: 1, label: UNLABELED, length: 0.02082346428697691, volume: 0.0010759436922801041,
  height: 0.6233552631578947}
- {id: 2, label: ARM_B, length: 0.1495086288758763, volume: 0.08419259392091814, height: 0.7648245614035086}
- {id: 3, label: BODY_UPARM, length: 0.07491420159285005, volume: 0.17313727248274008,
  height: 0.7177318295739348}
- {id: 4, label: HEAD_UPARM, length: 0.08266624979971986, volume: 0.1381691024836367,
  height: 0.9076023391812863}
- {id: 5, label: LEG_A, length: 0.18085070774965809, volume: 0.14641800412445083,
  height: 0.18954480796586068}
- {id: 6, label: LEG_A, length: 0.19078193642781163, volume: 0.11817448220209809,
  height: 0.1940789473684211}
- {id: 7, label: BODY_LEGS, length: 0.06027773431864402, volume: 0.1398726799964135,
  height: 0.4934210526315789}
- {id: 8, label: BODY, length: 0.028223304254105568, volume: 0.0683224244597866, height: 0.5986842105263157}
- {id: 9, label: LEG_B, length: 0.06961437067902006, volume: 0.05559042410113871,
  height: 0.5494417862838915}
- {id: 10, label: ARM_A, length: 0.08405281983976251, volume: 0.07092262171613019,
  height: 0.6353801169590643}
- {id: 11, label: UNLABELED, length: 0.02690128824962048, volume: 0.0026001972563435847,
  height: 0.5271929824561403}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 8]
- [3, 10]
- [5, 6]
- [5, 7]
- [6, 7]
- [7, 8]
- [7, 9]
- [8, 9]
- [8, 10]
- [9, 10]
- [9, 11]
- [10, 11]
