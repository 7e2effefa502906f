id: syn-4475
topology: BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1095
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1095
nodes:
- {id: 0, label: LEG_A, length: 0.2208704709416033, volume: 0.12256002763862499, height: 0.19587301587301584}
- {id: 1, label: BODY_LEGS, length: 0.1400622262986004, volume: 0.23406460528588705,
  height: 0.49999999999999994}
- {id: 2, label: LEG_B, length: 0.18983051245271748, volume: 0.09872171359474866,
  height: 0.2068376068376068}
- {id: 3, label: LOWARM_A, length: 0.08532770980319639, volume: 0.07782000345482812,
  height: 0.6387878787878787}
- {id: 4, label: BODY, length: 0.04453273374416382, volume: 0.036016583174987044,
  height: 0.6592592592592593}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.18041753582839049, volume: 0.32604940404214894,
  height: 0.8466666666666666}
- {id: 6, label: LOWARM_B, length: 0.08090587022642562, volume: 0.08671618586975298,
  height: 0.6232098765432098}
- {id: 7, label: LEG_A, length: 0.058052940704902446, volume: 0.018051476939022284,
  height: 0.011666666666666667}
edges:
- [0, 1]
- [0, 2]
- [0, 7]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
