id: syn-2974
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.21398107731240962, volume: 0.2313482894834911, height: 0.4648194271481942}
- {id: 1, label: ARM_B, length: 0.17055814191289292, volume: 0.11291644928076322,
  height: 0.8474470734744706}
- {id: 2, label: LOWBODY, length: 0.07245391597372304, volume: 0.1404188715808303,
  height: 0.7264840182648402}
- {id: 3, label: LEG_A, length: 0.2461667009054, volume: 0.26190653648356566, height: 0.2918066683897648}
- {id: 4, label: LOWBODY, length: 0.0590267913873654, volume: 0.03182529626593128,
  height: 0.811332503113325}
- {id: 5, label: BODY, length: 0.017264812229291774, volume: 0.01267049265856749,
  height: 0.8544520547945206}
- {id: 6, label: HEAD, length: 0.08381331196587763, volume: 0.1277483789222628, height: 0.9443493150684931}
- {id: 7, label: ARM_A, length: 0.13673524831303965, volume: 0.0811656853245882, height: 0.8522504892367906}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
