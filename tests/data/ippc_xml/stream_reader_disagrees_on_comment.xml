<error>-aodi/>io.moVe-car 1







>><!-->
r"Š</error>
