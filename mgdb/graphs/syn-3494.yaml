id: syn-3494
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.09661357460054487, volume: 0.09095327784191021,
  height: 0.8352941176470586}
- {id: 1, label: UNLABELED, length: 0.028595239113891408, volume: 0.003220122729205906,
  height: 0.9235294117647059}
- {id: 2, label: LOWARM_B, length: 0.0872314225938516, volume: 0.04252992283856857,
  height: 0.9752321981424149}
- {id: 3, label: LEG_B, length: 0.236222629651377, volume: 0.2703080381554165, height: 0.26613876319758667}
- {id: 4, label: BODY, length: 0.06557928940469458, volume: 0.14788261741296557, height: 0.6590849673202615}
- {id: 5, label: HEAD, length: 0.07995868903200745, volume: 0.08439151831824535, height: 0.8640522875816994}
- {id: 6, label: LOWARM_A, length: 0.08723142259385161, volume: 0.038398444619964764,
  height: 0.9752321981424149}
- {id: 7, label: ARM_A, length: 0.0966135746005449, volume: 0.09259371772282642, height: 0.835294117647059}
- {id: 8, label: LEG_A, length: 0.19335891929534524, volume: 0.22662373169694394,
  height: 0.4468720821661997}
- {id: 9, label: UNLABELED, length: 0.0285952391138914, volume: 0.003098608663952853,
  height: 0.9235294117647059}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 8]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 9]
- [7, 9]
