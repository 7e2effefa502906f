id: syn-4087
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 150
nodes:
- {id: 0, label: LOWARM_B, length: 0.05041383947844631, volume: 0.03813667775787048,
  height: 0.5225225225225226}
- {id: 1, label: ARM_B, length: 0.12241917805542825, volume: 0.09815715382646531,
  height: 0.7058362710536623}
- {id: 2, label: LOWBODY, length: 0.033048555112541934, volume: 0.03916048118761198,
  height: 0.5495495495495495}
- {id: 3, label: LOWBODY, length: 0.023769925409867717, volume: 0.024187356027642694,
  height: 0.5315315315315315}
- {id: 4, label: LEG_A, length: 0.21172063312474335, volume: 0.15600204760685948,
  height: 0.2230253509323276}
- {id: 5, label: LOWBODY, length: 0.08173611458209593, volume: 0.1885078065011518,
  height: 0.6481187069422362}
- {id: 6, label: BODY, length: 0.013167428297942943, volume: 0.015229076017404659,
  height: 0.7822822822822822}
- {id: 7, label: HEAD, length: 0.07658863868112104, volume: 0.11338622984386998, height: 0.8986486486486487}
- {id: 8, label: LEG_A, length: 0.1988750554691907, volume: 0.1670079344765805, height: 0.26320915510104703}
- {id: 9, label: ARM_A, length: 0.12762332840881546, volume: 0.11108267212695162,
  height: 0.6925675675675675}
- {id: 10, label: LEG_B, length: 0.02619961312453449, volume: 0.030714102892244688,
  height: 0.5234234234234235}
- {id: 11, label: LOWARM_A, length: 0.034437690255271824, volume: 0.018428461735346815,
  height: 0.5096525096525096}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [3, 4]
- [3, 5]
- [3, 8]
- [3, 10]
- [4, 5]
- [4, 8]
- [4, 10]
- [5, 6]
- [5, 8]
- [5, 10]
- [6, 7]
- [6, 9]
- [7, 9]
- [8, 10]
- [9, 10]
- [9, 11]
- [10, 11]
