# controller file (lgsim robustness --controller-file): the on-off baseline with its shipped defaults
type: bang_bang
