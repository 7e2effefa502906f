id: syn-2093
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.15591518496786588, volume: 0.0999768928598937, height: 0.8382675438596491}
- {id: 1, label: LEG_B, length: 0.18475482924482917, volume: 0.2383116382962335, height: 0.4802631578947367}
- {id: 2, label: UNLABELED, length: 0.027191638109052643, volume: 0.00439035662019564,
  height: 0.725563909774436}
- {id: 3, label: UNLABELED, length: 0.011971580914737875, volume: 0.0006932142031887853,
  height: 0.7192982456140349}
- {id: 4, label: BODY, length: 0.04495596772805115, volume: 0.037972733574674566,
  height: 0.7582846003898636}
- {id: 5, label: LOWBODY, length: 0.06211123048913357, volume: 0.12054224755449433,
  height: 0.6791979949874687}
- {id: 6, label: HEAD, length: 0.13353674935016113, volume: 0.1479627204806285, height: 0.9261695906432743}
- {id: 7, label: LEG_A, length: 0.21167605331356493, volume: 0.2545636601709928, height: 0.2837171052631579}
- {id: 8, label: UNLABELED, length: 0.011971580914737875, volume: 0.0014634522067318802,
  height: 0.7149122807017544}
- {id: 9, label: ARM_A, length: 0.15591518496786586, volume: 0.09412308403296618,
  height: 0.8378563596491228}
edges:
- [0, 4]
- [0, 5]
- [0, 6]
- [0, 9]
- [1, 5]
- [1, 7]
- [2, 3]
- [2, 8]
- [3, 4]
- [3, 8]
- [4, 5]
- [4, 6]
- [4, 8]
- [4, 9]
- [5, 6]
- [5, 7]
- [5, 9]
- [6, 9]
