# The Qt desktop shell arrives with issue 6; until then the README run command
# shows the model with kinesim-cmd info.
