// kinesim [MODEL.osim] [MOTION.mot] [--screenshot out.png]
#include <QApplication>

#include "app/shell/application.h"

int main(int argc, char** argv) { return kinesim::runApplication(argc, argv); }
