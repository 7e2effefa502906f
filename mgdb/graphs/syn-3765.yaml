id: syn-3765
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 450
nodes:
- {id: 0, label: LOWARM_A, length: 0.059038344409651757, volume: 0.04079816980172852,
  height: 0.6429687500000001}
- {id: 1, label: UNLABELED, length: 0.02050828977673583, volume: 0.005083884087442807,
  height: 0.6093750000000001}
- {id: 2, label: LOWBODY, length: 0.04347626354458328, volume: 0.02478393492628368,
  height: 0.6114583333333333}
- {id: 3, label: LEG_B, length: 0.19445020975051266, volume: 0.11769191662430097,
  height: 0.20625000000000002}
- {id: 4, label: BODY_LEGS, length: 0.10993052572301364, volume: 0.23017285205897306,
  height: 0.5065972222222223}
- {id: 5, label: BODY, length: 0.09541166823369283, volume: 0.16929334011184544, height: 0.706640625}
- {id: 6, label: HEAD_UPARM, length: 0.10976638527661553, volume: 0.1971276054905948,
  height: 0.895138888888889}
- {id: 7, label: LEG_A, length: 0.2073448091851829, volume: 0.1154041687849517, height: 0.19411764705882356}
- {id: 8, label: ARM_A, length: 0.16007350410001148, volume: 0.09964412811387899,
  height: 0.7005208333333334}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
