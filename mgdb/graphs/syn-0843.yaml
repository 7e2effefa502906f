id: syn-0843
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17617031787016071, volume: 0.11141887062187278,
  height: 0.7627627627627628}
- {id: 1, label: BODY, length: 0.08043258011921658, volume: 0.15761258041458187, height: 0.6765765765765764}
- {id: 2, label: LEG_B, length: 0.26483057162644513, volume: 0.2781451036454611, height: 0.29054054054054046}
- {id: 3, label: HEAD, length: 0.08826848524503401, volume: 0.12088992137240888, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.21713802711915664, volume: 0.22114010007147963,
  height: 0.4512802275960172}
- {id: 5, label: ARM_A, length: 0.1731600180199871, volume: 0.11079342387419587, height: 0.7632632632632632}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
