#include "KeyframeDialog.h"

#include "common/Error.h"
#include "io/ToolTrackCsv.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <optional>

namespace sf::widgets {
namespace {

enum Column { Time, X, Y, Z, Qx, Qy, Qz, Qw, Columns };
const char* const kColumnNames[] = {"Time (s)", "X (m)", "Y (m)", "Z (m)", "Turn qx", "qy", "qz", "qw"};

// Eight digits to read; rounding noise (1e-18 for a zero) shows as 0.
QString number(double v) { return QString::number(std::abs(v) < 1e-15 ? 0.0 : v, 'g', 8); }

// A cell shows its value rounded and keeps the exact one, used while the text is untouched,
// so that editing one cell does not round the others.
QTableWidgetItem* valueItem(double v) {
    auto* item = new QTableWidgetItem(number(v));
    item->setData(Qt::UserRole, v);
    return item;
}

// An empty cell is "not given" (for the turn); anything else must be a number.
std::optional<double> cellValue(const QTableWidget* table, int row, int column, bool& empty) {
    const QTableWidgetItem* item = table->item(row, column);
    const QString text = item ? item->text().trimmed() : QString();
    empty = text.isEmpty();
    if (empty)
        return std::nullopt;
    if (const QVariant exact = item->data(Qt::UserRole); exact.isValid() && text == number(exact.toDouble()))
        return exact.toDouble();
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        throw InvalidParameter("row " + std::to_string(row + 1) + ", " + kColumnNames[column],
                               "'" + text.toStdString() + "' is not a number");
    return v;
}

} // namespace

KeyframeDialog::KeyframeDialog(QWidget* parent) : QDialog(parent) {
    setObjectName("keyframeDialog");
    setWindowTitle(tr("Keyframes"));
    auto* column = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    column->addLayout(form);
    name_ = new QLineEdit(this);
    name_->setObjectName("keyframeName");
    name_->setToolTip(tr("The trajectory's name (made unique in the project)"));
    form->addRow(tr("Name"), name_);
    interpolation_ = new QComboBox(this);
    interpolation_->setObjectName("keyframeInterpolation");
    for (std::size_t i = 0; i < std::size(kInterpolationLabels); ++i)
        interpolation_->addItem(tr(kInterpolationLabels[i]), int(i));
    interpolation_->setToolTip(tr(kInterpolation.tooltip));
    form->addRow(tr(kInterpolation.label), interpolation_);
    test_ = new QCheckBox(tr("Held out for testing"), this);
    test_->setObjectName("keyframeTest");
    form->addRow(test_);

    table_ = new QTableWidget(0, Columns, this);
    table_->setObjectName("keyframeTable");
    QStringList headers;
    for (const char* h : kColumnNames)
        headers << tr(h);
    table_->setHorizontalHeaderLabels(headers);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setWordWrap(false);
    table_->setToolTip(tr("One row a keyframe: its time, where the tool's centre is, and optionally "
                          "how the tool is turned (a quaternion; leave the four cells empty for none)"));
    table_->setMinimumSize(640, 220);
    column->addWidget(table_, 1);

    auto* rowButtons = new QHBoxLayout;
    auto* add = new QPushButton(tr("Add Row"), this);
    add->setObjectName("addKeyframe");
    add->setToolTip(tr("A keyframe after the selected one (or at the end): half a second later, "
                       "at the same place"));
    auto* remove = new QPushButton(tr("Remove Rows"), this);
    remove->setObjectName("removeKeyframes");
    remove->setToolTip(tr("Remove the selected keyframes"));
    auto* import = new QPushButton(tr("Import CSV…"), this);
    import->setObjectName("importKeyframes");
    import->setToolTip(tr("Replace the table with the rows of a CSV file: t,x,y,z[,qx,qy,qz,qw]"));
    rowButtons->addWidget(add);
    rowButtons->addWidget(remove);
    rowButtons->addWidget(import);
    rowButtons->addStretch();
    frames_ = new QLabel(this);
    frames_->setObjectName("keyframeFrames");
    rowButtons->addWidget(frames_);
    column->addLayout(rowButtons);
    error_ = new QLabel(this);
    error_->setObjectName("keyframeError");
    error_->setWordWrap(true);
    error_->setStyleSheet("color: #d04040;");
    error_->hide();
    column->addWidget(error_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    column->addWidget(buttons);

    connect(buttons, &QDialogButtonBox::accepted, this, &KeyframeDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &KeyframeDialog::reject);
    connect(add, &QPushButton::clicked, this, &KeyframeDialog::addRow);
    connect(remove, &QPushButton::clicked, this, &KeyframeDialog::removeRows);
    connect(import, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Import Keyframes"), QString(),
                                                          tr("CSV files (*.csv);;All files (*)"));
        if (!path.isEmpty())
            importCsv(path);
    });
    connect(table_, &QTableWidget::itemChanged, this, [this] {
        edited_ = true;
        updateFrameCount();
    });
    connect(name_, &QLineEdit::textEdited, this, [this] { edited_ = true; });
    connect(test_, &QCheckBox::toggled, this, [this] { edited_ = true; });
    connect(interpolation_, &QComboBox::currentIndexChanged, this, [this] {
        edited_ = true;
        updateFrameCount();
    });
}

void KeyframeDialog::setTrack(const KeyframeTrack& track, const QString& name, bool test, double frameSeconds) {
    original_ = track;
    frameSeconds_ = frameSeconds;
    name_->setText(name);
    test_->setChecked(test);
    interpolation_->setCurrentIndex(int(track.interpolation));
    setRows(track.keyframes);
    error_->hide();
    edited_ = false;
}

void KeyframeDialog::setRows(const std::vector<Keyframe>& keyframes) {
    const QSignalBlocker block(table_);
    table_->setRowCount(int(keyframes.size()));
    for (int r = 0; r < int(keyframes.size()); ++r) {
        const Keyframe& k = keyframes[std::size_t(r)];
        const bool turned = !k.pose.orientation.isApprox(Eigen::Quaterniond::Identity(), 0.0);
        const double values[] = {k.time,
                                 k.pose.position.x(),
                                 k.pose.position.y(),
                                 k.pose.position.z(),
                                 k.pose.orientation.x(),
                                 k.pose.orientation.y(),
                                 k.pose.orientation.z(),
                                 k.pose.orientation.w()};
        for (int c = 0; c < Columns; ++c)
            table_->setItem(r, c, c < Qx || turned ? valueItem(values[c]) : new QTableWidgetItem());
    }
    updateFrameCount();
}

KeyframeTrack KeyframeDialog::track() const {
    if (!edited_)
        return original_;
    KeyframeTrack track;
    track.interpolation = Interpolation(interpolation_->currentData().toInt());
    for (int r = 0; r < table_->rowCount(); ++r) {
        Keyframe k;
        bool empty = false;
        double v[Columns] = {};
        for (int c = Time; c <= Z; ++c) {
            const std::optional<double> value = cellValue(table_, r, c, empty);
            if (!value)
                throw InvalidParameter("row " + std::to_string(r + 1) + ", " + kColumnNames[c], "is empty");
            v[c] = *value;
        }
        int given = 0;
        for (int c = Qx; c <= Qw; ++c) {
            const std::optional<double> value = cellValue(table_, r, c, empty);
            given += !empty;
            v[c] = value.value_or(0.0);
        }
        if (given != 0 && given != 4)
            throw InvalidParameter("row " + std::to_string(r + 1),
                                   "a turn needs all four quaternion cells, or none");
        k.time = v[Time];
        k.pose.position = {v[X], v[Y], v[Z]};
        if (given == 4)
            k.pose.orientation = Eigen::Quaterniond(v[Qw], v[Qx], v[Qy], v[Qz]);
        track.keyframes.push_back(k);
    }
    validateKeyframes(track);
    const double span = track.keyframes.back().time - track.keyframes.front().time;
    if (span / frameSeconds_ + 1.0 > double(kMaxTrajectoryFrames))
        throw InvalidParameter("keyframes", "they span " + std::to_string(span) + " s, more than " +
                                                std::to_string(kMaxTrajectoryFrames) + " frames");
    return track;
}

QString KeyframeDialog::name() const { return name_->text().trimmed(); }

bool KeyframeDialog::test() const { return test_->isChecked(); }

QString KeyframeDialog::error() const { return error_->text(); }

void KeyframeDialog::showError(const QString& text) {
    error_->setText(text);
    error_->setVisible(!text.isEmpty());
}

bool KeyframeDialog::importCsv(const QString& path) {
    try {
        const KeyframeTrack track =
            readToolTrackCsv(path.toStdString(), Interpolation(interpolation_->currentData().toInt()));
        setRows(track.keyframes);
        edited_ = true;
        if (name_->text().isEmpty())
            name_->setText(QFileInfo(path).completeBaseName());
        showError({});
        return true;
    } catch (const Error& e) {
        showError(QString::fromStdString(e.what()));
        return false;
    }
}

void KeyframeDialog::accept() {
    try {
        track();
    } catch (const Error& e) {
        showError(QString::fromStdString(e.what()));
        return;
    }
    if (name().isEmpty()) {
        showError(tr("The trajectory needs a name."));
        return;
    }
    showError({});
    QDialog::accept();
}

void KeyframeDialog::addRow() {
    const int after = table_->currentRow() >= 0 ? table_->currentRow() : table_->rowCount() - 1;
    const int row = after + 1;
    table_->insertRow(row);
    const QSignalBlocker block(table_);
    for (int c = 0; c < Columns; ++c) {
        const QTableWidgetItem* from = after >= 0 ? table_->item(after, c) : nullptr;
        QString text = from ? from->text() : (c <= Z ? QStringLiteral("0") : QString());
        if (c == Time && from) {
            bool ok = false;
            const double t = from->text().toDouble(&ok);
            text = ok ? number(t + 0.5) : QString();
        }
        auto* item = new QTableWidgetItem(text);
        if (from && c != Time)
            item->setData(Qt::UserRole, from->data(Qt::UserRole)); // the same place, exactly
        table_->setItem(row, c, item);
    }
    edited_ = true;
    table_->setCurrentCell(row, Time);
    updateFrameCount();
}

void KeyframeDialog::removeRows() {
    std::vector<int> rows;
    for (const QModelIndex& index : table_->selectionModel()->selectedRows())
        rows.push_back(index.row());
    if (rows.empty() && table_->currentRow() >= 0)
        rows.push_back(table_->currentRow());
    std::sort(rows.rbegin(), rows.rend());
    for (int r : rows)
        table_->removeRow(r);
    edited_ = edited_ || !rows.empty();
    updateFrameCount();
}

// "151 frames at 10 ms", or why the table is not a track yet.
void KeyframeDialog::updateFrameCount() {
    try {
        const KeyframeTrack t = track();
        const double span = t.keyframes.back().time - t.keyframes.front().time;
        frames_->setText(tr("%1 frames at %2 ms").arg(qint64(std::ceil(span / frameSeconds_ - 1e-9)) + 1)
                             .arg(frameSeconds_ * 1e3, 0, 'g', 4));
    } catch (const Error&) {
        frames_->setText(tr("not a path yet"));
    }
}

} // namespace sf::widgets
