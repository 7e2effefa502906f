id: syn-3879
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1140
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1140
nodes:
- {id: 0, label: UNLABELED, length: 0.044913341523824896, volume: 0.005813202428626793,
  height: 0.17789757412398927}
- {id: 1, label: BODY_LEGS, length: 0.12599766281917837, volume: 0.085389484562718,
  height: 0.09973045822102432}
- {id: 2, label: LEG_B, length: 0.06736155228743165, volume: 0.04043405244800414,
  height: 0.3018867924528302}
- {id: 3, label: BODY_LEGS, length: 0.20255812488385755, volume: 0.49825603927141193,
  height: 0.6748231132075473}
- {id: 4, label: LEG_A, length: 0.08095836644764547, volume: 0.044697067562330446,
  height: 0.2830188679245284}
- {id: 5, label: ARM_B, length: 0.2005778239440469, volume: 0.10838392972484175, height: 0.7947299934938193}
- {id: 6, label: ARM_A, length: 0.18654254451799074, volume: 0.0977909830771218, height: 0.7802236198462615}
- {id: 7, label: HEAD, length: 0.0910905835760246, volume: 0.11923524092494509, height: 0.9616352201257864}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [5, 6]
- [5, 7]
- [6, 7]
