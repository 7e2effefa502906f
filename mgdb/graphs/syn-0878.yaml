id: syn-0878
topology: ARM+BODY+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM*2/c3
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.07740635265968521, volume: 0.09612783226242813,
  height: 0.621535181236674}
- {id: 1, label: LOWBODY, length: 0.028231680561900296, volume: 0.03288806222522827,
  height: 0.5940298507462688}
- {id: 2, label: LEG_B, length: 0.23527303062510901, volume: 0.22066283395333106,
  height: 0.27957772115034585}
- {id: 3, label: BODY_UPARM, length: 0.05014113566326314, volume: 0.10280689888400406,
  height: 0.7014925373134329}
- {id: 4, label: LEG_A, length: 0.22111024696930692, volume: 0.17551572539736215,
  height: 0.24925373134328363}
- {id: 5, label: HEAD_UPARM, length: 0.07395108699901086, volume: 0.1746702739262766,
  height: 0.8880597014925373}
- {id: 6, label: LOWARM_A, length: 0.05680301657173046, volume: 0.0339871491376395,
  height: 0.5029850746268657}
- {id: 7, label: UNLABELED, length: 0.013442068755165296, volume: 0.0027054447074737905,
  height: 0.5621890547263682}
- {id: 8, label: ARM_A, length: 0.08783491040679797, volume: 0.09638146770375379,
  height: 0.7276119402985074}
- {id: 9, label: LOWARM_B, length: 0.06341740208187038, volume: 0.0312817044301657,
  height: 0.5447761194029851}
- {id: 10, label: BODY, length: 0.04336094781656514, volume: 0.02705444707473791,
  height: 0.5951492537313433}
- {id: 11, label: UNLABELED, length: 0.04902812088959545, volume: 0.005918160297598916,
  height: 0.5597014925373134}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [1, 7]
- [2, 4]
- [2, 6]
- [2, 7]
- [3, 5]
- [3, 8]
- [4, 6]
- [4, 7]
- [5, 8]
- [6, 7]
- [6, 9]
- [6, 11]
- [7, 9]
- [7, 10]
- [8, 10]
- [8, 11]
- [9, 10]
- [9, 11]
- [10, 11]
