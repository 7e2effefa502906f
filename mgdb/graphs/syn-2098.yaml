id: syn-2098
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arm_on_body_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.1891908307065919, volume: 0.1043609022556391, height: 0.7364893171344782}
- {id: 1, label: LEG_B, length: 0.2608070951394863, volume: 0.2492481203007519, height: 0.2683982683982684}
- {id: 2, label: BODY, length: 0.01285503369396496, volume: 0.01330827067669173, height: 0.7662337662337662}
- {id: 3, label: HEAD_UPARM, length: 0.10164122125535581, volume: 0.15984962406015038,
  height: 0.8954203691045793}
- {id: 4, label: LOWBODY, length: 0.0796963060640067, volume: 0.15751879699248122,
  height: 0.6623376623376622}
- {id: 5, label: LEG_A, length: 0.26036907048833824, volume: 0.22639097744360906,
  height: 0.2683982683982684}
- {id: 6, label: ARM_A, length: 0.09544044265225628, volume: 0.08932330827067671,
  height: 0.7219251336898395}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
