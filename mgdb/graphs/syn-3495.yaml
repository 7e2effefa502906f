id: syn-3495
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c4
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
nodes:
- {id: 0, label: LOWARM_A, length: 0.07321994674001146, volume: 0.023691776883266246,
  height: 0.9105763517528224}
- {id: 1, label: ARM_B, length: 0.08625046752252859, volume: 0.09252443933294997,
  height: 0.7861952861952862}
- {id: 2, label: LOWARM_B, length: 0.07812935222284458, volume: 0.03530764807360552,
  height: 0.9660493827160496}
- {id: 3, label: LEG_B, length: 0.17647380530305765, volume: 0.2548016101207591, height: 0.24152236652236656}
- {id: 4, label: LOWBODY, length: 0.05003204465727106, volume: 0.04928119608970673,
  height: 0.4972943722943723}
- {id: 5, label: BODY, length: 0.04598474143510934, volume: 0.10103507763082231, height: 0.5763403263403263}
- {id: 6, label: HEAD, length: 0.07134531535866764, volume: 0.05756181713628522, height: 0.8178847296494356}
- {id: 7, label: LEG_A, length: 0.18128099986003207, volume: 0.2442208165612421, height: 0.24152236652236656}
- {id: 8, label: LOWARM_A, length: 0.07290350715510435, volume: 0.020299022426682002,
  height: 0.9096850861556746}
- {id: 9, label: ARM_A, length: 0.08625046752252859, volume: 0.08970672800460035,
  height: 0.7861952861952863}
- {id: 10, label: LOWARM_B, length: 0.07812935222284458, volume: 0.031569867740080505,
  height: 0.9660493827160496}
edges:
- [0, 1]
- [0, 2]
- [0, 6]
- [0, 8]
- [0, 10]
- [1, 2]
- [1, 5]
- [1, 6]
- [1, 9]
- [2, 6]
- [2, 8]
- [2, 10]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 9]
- [6, 8]
- [6, 9]
- [6, 10]
- [8, 9]
- [8, 10]
- [9, 10]
