id: syn-4174
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1050
nodes:
- {id: 0, label: LEG_A, length: 0.07206907717017391, volume: 0.042977458508793656,
  height: 0.25333333333333335}
- {id: 1, label: LEG_B, length: 0.08749785424153872, volume: 0.13301956898687142,
  height: 0.4183703703703703}
- {id: 2, label: UNLABELED, length: 0.04818394150392853, volume: 0.008793658657418876,
  height: 0.3093333333333333}
- {id: 3, label: LEG_A, length: 0.027002361268987515, volume: 0.016472628189249446,
  height: 0.1511111111111111}
- {id: 4, label: UNLABELED, length: 0.021578256843115817, volume: 0.009660639088432003,
  height: 0.16266666666666665}
- {id: 5, label: UNLABELED, length: 0.017065666493964696, volume: 0.0004954173891503591,
  height: 0.34}
- {id: 6, label: ARM_A, length: 0.14353614281028845, volume: 0.07988605400049541,
  height: 0.7451282051282052}
- {id: 7, label: LEG_B, length: 0.0821099395699733, volume: 0.03728015853356453, height: 0.0611764705882353}
- {id: 8, label: LEG_A, length: 0.061325035943207096, volume: 0.039509536784741145,
  height: 0.24}
- {id: 9, label: UNLABELED, length: 0.022489770919836404, volume: 0.008298241268268516,
  height: 0.3146666666666667}
- {id: 10, label: BODY, length: 0.01746234310213949, volume: 0.021179093386177857,
  height: 0.7933333333333333}
- {id: 11, label: HEAD, length: 0.06955686342515975, volume: 0.09611097349516967,
  height: 0.9066666666666664}
- {id: 12, label: LEG_B, length: 0.06559734793873208, volume: 0.0994550408719346,
  height: 0.4006837606837607}
- {id: 13, label: LOWBODY, length: 0.10593795930443246, volume: 0.3096358682189745,
  height: 0.633131313131313}
- {id: 14, label: ARM_B, length: 0.15858743946452183, volume: 0.09722566262075799,
  height: 0.7414285714285714}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 12]
- [1, 13]
- [2, 5]
- [2, 9]
- [3, 4]
- [4, 7]
- [4, 8]
- [5, 9]
- [6, 10]
- [6, 11]
- [7, 8]
- [8, 9]
- [8, 12]
- [9, 12]
- [10, 11]
- [10, 13]
- [10, 14]
- [12, 13]
- [13, 14]
