id: syn-0492
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 1
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18814816454007613, volume: 0.19202266782911945,
  height: 0.7652807391613362}
- {id: 1, label: BODY, length: 0.08006523868723893, volume: 0.14058413251961638, height: 0.7321086873325681}
- {id: 2, label: HEAD, length: 0.0687312292742929, volume: 0.11323016564952049, height: 0.9330619629127093}
- {id: 3, label: LEG_B, length: 0.23439056747163414, volume: 0.1949651264167393, height: 0.2710864283234987}
- {id: 4, label: UNLABELED, length: 0.015398537882152058, volume: 0.007519616390584132,
  height: 0.6019900497512438}
- {id: 5, label: LEG_A, length: 0.22580498228260082, volume: 0.18897122929380994,
  height: 0.28394612304331995}
- {id: 6, label: ARM_A, length: 0.18746127986200503, volume: 0.16270706190061027,
  height: 0.7828713574982232}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
