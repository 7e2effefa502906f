id: syn-1310
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.20918943283394217, volume: 0.2161796536796537, height: 0.28571428571428575}
- {id: 1, label: LOWBODY, length: 0.09196032133969968, volume: 0.23403679653679654,
  height: 0.6563251563251563}
- {id: 2, label: ARM_B, length: 0.18138910487866206, volume: 0.09185606060606061,
  height: 0.6898477866219804}
- {id: 3, label: LEG_A, length: 0.23522019148292972, volume: 0.24567099567099568,
  height: 0.2621256294725683}
- {id: 4, label: BODY, length: 0.019041820558602107, volume: 0.02840909090909091,
  height: 0.791125541125541}
- {id: 5, label: HEAD, length: 0.07892461258721058, volume: 0.11160714285714285, height: 0.9025974025974025}
- {id: 6, label: ARM_A, length: 0.16136429608439742, volume: 0.07129329004329005,
  height: 0.8215007215007212}
- {id: 7, label: UNLABELED, length: 0.02291022023455613, volume: 0.000946969696969697,
  height: 0.7997835497835499}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
