id: syn-4012
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 810
nodes:
- {id: 0, label: LEG_A, length: 0.06082408146914886, volume: 0.022555459164704424,
  height: 0.42807017543859643}
- {id: 1, label: LEG_B, length: 0.1449532765098246, volume: 0.06878175734291733, height: 0.17754385964912278}
- {id: 2, label: LEG_A, length: 0.08191848328305776, volume: 0.10323460156153179,
  height: 0.48287385129490396}
- {id: 3, label: LOWBODY, length: 0.07403143647726323, volume: 0.21031106704672203,
  height: 0.6964380648591175}
- {id: 4, label: LEG_B, length: 0.04712960486434892, volume: 0.07373900111537986,
  height: 0.5358187134502924}
- {id: 5, label: LEG_A, length: 0.17929055755095852, volume: 0.09443549386541082,
  height: 0.22184493491793997}
- {id: 6, label: ARM_B, length: 0.12250795772297772, volume: 0.09579873590283802,
  height: 0.6475838719606033}
- {id: 7, label: BODY, length: 0.03536000651055041, volume: 0.06754244639980171, height: 0.8138401559454193}
- {id: 8, label: HEAD_UPARM, length: 0.08627245591493302, volume: 0.16532407981162472,
  height: 0.9298245614035091}
- {id: 9, label: ARM_A, length: 0.167712139696937, volume: 0.09827735778906926, height: 0.7231968810916181}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [6, 7]
- [7, 8]
- [7, 9]
- [8, 9]
