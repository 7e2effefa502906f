id: syn-4602
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 645
nodes:
- {id: 0, label: LEG_B, length: 0.19660930942490676, volume: 0.21962029991874124,
  height: 0.3982511923688395}
- {id: 1, label: LEG_A, length: 0.27062921731347, volume: 0.2263426165324666, height: 0.3109243697478992}
- {id: 2, label: BODY, length: 0.07832119032604624, volume: 0.2003398094112433, height: 0.7382352941176473}
- {id: 3, label: ARM_A, length: 0.21502050866809064, volume: 0.11272807859939427,
  height: 0.7073529411764705}
- {id: 4, label: ARM_B, length: 0.14444915581472692, volume: 0.09787988476028664,
  height: 0.7373303167420814}
- {id: 5, label: HEAD, length: 0.09497061845275939, volume: 0.1430893107778681, height: 0.9068014705882353}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
